// simulate(): a case and a request to the time-domain model of timedomain/ (docs/simulation.md).
// solve() runs once on the case at the request's speed, heading and frequency: it gives the
// equilibrium, the floating position, the mass and the strip coefficients; simulation_model.*
// turns them into the craft model.
#include "seakeep/seakeeping/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <future>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "load_hull.hpp"
#include "simulation_model.hpp"
#include "simulation_setup.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/core/number_format.hpp"
#include "seakeep/core/validate.hpp"
#include "seakeep/seakeeping/solve.hpp"
#include "seakeep/waves/spectrum.hpp"
#include "seakeep/acv_kernel/kernel_table.hpp"

namespace seakeep::seakeeping {

std::vector<double> SimulationResult::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range("simulation result has no column '" + name + "'");
  const auto j = static_cast<std::size_t>(it - columns.begin());
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(row[j]);
  return out;
}

namespace {

using timedomain::WaveField;

constexpr int kMemoryFrequencies = 100;

void check(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw core::InputError("simulate", field, message);
}

void validate(const SimulationRequest& q) {
  const WaveTrain& w = q.wave;
  check(std::isfinite(q.speed) && q.speed >= 0.0, "speed", "must be finite and >= 0");
  check(std::isfinite(q.heading), "heading", "must be finite");
  check(std::isfinite(q.duration) && q.duration > 0.0, "duration", "must be positive");
  check(std::isfinite(q.dt) && q.dt > 0.0 && q.dt <= q.duration, "dt", "must be positive and not above the duration");
  check(std::isfinite(q.start_time) && q.start_time >= 0.0, "start_time", "must be finite and >= 0");
  check(q.integrator == "dopri5" || q.integrator == "rk4", "integrator", "'" + q.integrator + "' is not one of dopri5, rk4");
  check(q.memory == "cummins" || q.memory == "constant", "memory", "'" + q.memory + "' is not one of cummins, constant");
  check(!q.constant_omega || (std::isfinite(*q.constant_omega) && *q.constant_omega > 0.0), "constant_omega", "must be positive");
  check(std::isfinite(w.ramp_cycles) && w.ramp_cycles >= 0.0, "ramp_cycles", "must be >= 0");
  check(std::isfinite(q.course_keeping_period) && q.course_keeping_period >= 0.0, "course_keeping_period", "must be >= 0 (0: free yaw)");
  switch (w.kind) {
    case WaveTrain::Kind::Calm: break;
    case WaveTrain::Kind::Regular:
      check(std::isfinite(w.height) && w.height > 0.0, "height", "a regular wave needs a positive height");
      check(std::isfinite(w.period) && w.period > 0.0, "period", "a regular wave needs a positive period");
      break;
    case WaveTrain::Kind::Solitary:
      check(std::isfinite(w.height) && w.height > 0.0, "height", "a solitary wave needs a positive height");
      check(std::isfinite(w.depth) && w.depth > 0.0, "depth", "a solitary wave needs a finite positive depth");
      check(std::isfinite(w.crest_time), "crest_time", "must be finite");
      break;
    case WaveTrain::Kind::Explosion:
      check(std::isfinite(w.yield_kt) && w.yield_kt > 0.0, "yield", "an explosion needs a positive yield (kt)");
      check(std::isfinite(w.range) && w.range > 0.0, "range", "an explosion needs a positive stand-off range");
      check(!w.burst_depth || (std::isfinite(*w.burst_depth) && *w.burst_depth <= 0.0), "burst_depth", "must be <= 0 (below the surface)");
      check(w.depth > 0.0, "depth", "must be positive");
      break;
    case WaveTrain::Kind::Irregular:
      check(w.spectrum == "jonswap" || w.spectrum == "pierson-moskowitz" || w.spectrum == "bretschneider", "spectrum",
            "'" + w.spectrum + "' is not one of jonswap, pierson-moskowitz, bretschneider");
      check(std::isfinite(w.hs) && w.hs > 0.0, "hs", "must be positive");
      check(std::isfinite(w.tp) && w.tp > 0.0, "tp", "must be positive");
      check(std::isfinite(w.gamma) && w.gamma >= 1.0, "gamma", "must be >= 1");
      break;
  }
}

// The wave frequency and heading of the condition whose strip coefficients are the constant ones.
struct CoefficientCondition {
  double omega = 0.0, heading = 0.0;
};

// The wave train along the track. `duration` comes in as the run's end time and may be shortened
// (an explosion run ends where the craft enters the crater's near field).
std::shared_ptr<const WaveField> wave_field(const RaoCase& c, const SimulationRequest& q, double length, double encounter,
                                            std::vector<std::string>& warnings, double& duration) {
  const WaveTrain& w = q.wave;
  const double g = c.fluid.g;
  switch (w.kind) {
    case WaveTrain::Kind::Calm: return std::make_shared<timedomain::CalmWater>();
    case WaveTrain::Kind::Regular: {
      const double omega = 2.0 * core::kPi / w.period, k = omega * omega / g;
      const double ramp = w.ramp_cycles * 2.0 * core::kPi / std::max(std::abs(encounter), 1e-9);
      return std::make_shared<timedomain::ComponentWaves>(
          std::vector<waves::WaveComponent>{{omega, 0.5 * w.height, 0.0, q.heading, k}}, ramp);
    }
    case WaveTrain::Kind::Solitary:
      // Its crest passes G (at X = U t0) at t0.
      return std::make_shared<timedomain::SolitaryField>(w.height, w.depth, q.heading, w.crest_time,
                                                         q.speed * w.crest_time * std::cos(q.heading), g);
    case WaveTrain::Kind::Explosion: {
      waves::ExplosionInput in;
      in.yield_kt = w.yield_kt;
      in.water_depth = w.depth;
      in.burst_depth = w.burst_depth;
      in.g = g;
      const waves::ExplosionSource src = waves::explosion_source(in);
      warnings.insert(warnings.end(), src.warnings.begin(), src.warnings.end());
      if (src.regime == waves::DepthRegime::Shallow)
        throw core::InputError("simulate", "depth", "shallow-water explosions have no crater model for the exact field (use --wave solitary)");
      timedomain::ExplosionTrack t;
      t.crater = src.crater;
      t.depth = w.depth;
      t.g = g;
      // The waves arrive at G travelling in the heading's direction: the burst lies behind them.
      t.burst_x = -w.range * std::cos(q.heading);
      t.burst_y = -w.range * std::sin(q.heading);
      t.speed = q.speed;
      t.half_width = 0.75 * length + 20.0;
      const double r0 = t.crater.radius;
      // The linear field does not hold in the crater's near field, where the waves break (Le
      // Mehaute 1971): the run stops when a point of the craft comes within 2 R0 of the burst.
      const double near = kNearFieldRadii * r0 + t.half_width;
      if (w.range <= near)
        throw core::InputError("simulate", "range", "stand-off " + core::check::number(w.range) + " m is within " +
                                                        core::check::number(near) + " m of the burst: " +
                                                        core::check::number(kNearFieldRadii) + " crater radii (R0 = " +
                                                        core::check::number(r0) + " m) plus the craft's reach");
      if (q.speed > 0.0 && std::abs(t.burst_y) < near && t.burst_x > 0.0) {
        const double t_near = (t.burst_x - std::sqrt(near * near - t.burst_y * t.burst_y)) / q.speed;
        if (t_near < duration) {
          duration = q.start_time + std::floor((t_near - q.start_time) / q.dt) * q.dt;
          warnings.push_back("the run ends at t = " + core::check::number(duration) + " s, where the craft comes within " +
                             core::check::number(kNearFieldRadii) + " crater radii (R0 = " + core::check::number(r0) +
                             " m) of the burst: the linear field does not hold nearer");
        }
      }
      t.start = q.start_time;
      t.duration = duration + q.dt;
      t.threads = q.threads;
      return std::make_shared<timedomain::ExplosionField>(t);
    }
    case WaveTrain::Kind::Irregular: {
      std::unique_ptr<waves::WaveSpectrum> s;
      if (w.spectrum == "jonswap") {
        waves::JonswapParameters p;
        p.hs = w.hs;
        p.tp = w.tp;
        p.gamma = w.gamma;
        s = std::make_unique<waves::Jonswap>(p);
      } else {
        s = std::make_unique<waves::PiersonMoskowitz>(w.hs, w.tp);
      }
      waves::RealisationOptions o;
      o.seed = w.seed;
      o.mean_heading = q.heading;
      o.components = 200;
      const waves::SeaRealisation sea = waves::random_phase_sea(*s, o);
      return std::make_shared<timedomain::ComponentWaves>(sea.components, w.ramp_cycles * w.tp);
    }
  }
  return std::make_shared<timedomain::CalmWater>();
}

// The cushion-generated waves of the request's kernel table over the model's cells.
std::shared_ptr<const timedomain::VehicleWaveModel> vehicle_waves(const RaoCase& c, const timedomain::CraftModel& m,
                                                                   const SimulationRequest& q) {
  if (!m.cushion) throw core::InputError("simulate", "kernel_table", "cushion-generated waves need a [cushion]");
  auto table = std::make_shared<const acv_kernel::KernelTable>(acv_kernel::read_table(q.kernel_table));
  const double a = 0.5 * m.cushion->craft.cells.front().length, h = table->spec.params.depth;
  const bool deep = !std::isfinite(q.wave.depth);
  if (std::isfinite(h) == deep || (!deep && std::abs(h * a - q.wave.depth) > 1e-6 * q.wave.depth))
    throw core::InputError(q.kernel_table, "depth", "the table's depth h = " + core::check::number(h) + " (H = h a = " +
                                                        core::check::number(h * a) + " m) is not the water depth " +
                                                        core::check::number(q.wave.depth) + " m");
  std::vector<double> x, y, length, beam, p0;
  for (std::size_t i = 0; i < m.cushion->cells.size(); ++i) {
    const auto& cell = m.cushion->craft.cells[i];
    x.push_back(cell.x_centre);
    y.push_back(cell.y_centre);
    length.push_back(cell.length);
    beam.push_back(cell.beam);
    p0.push_back(m.cushion->cells[i].p0);
  }
  auto model = std::make_shared<const timedomain::VehicleWaveModel>(
      timedomain::vehicle_wave_model(q.kernel_table, std::move(table), x, y, length, beam, p0, c.fluid.rho, c.fluid.g));
  // The coupling is explicit: the water's compliance (A / rho g, ten times the air's for the ACV,
  // docs/cushion.md 2.7) acts through the convolution of the accepted steps. It is stable when
  // the kernel's step ds resolves the cushion's air spring, omega_a ds <= 1 with omega_a^2 =
  // n g P0 / (p0 h_c) (docs/cushion.md check 2.6-1), and the time step is at most ds / 2
  // (measured on the ACV example: ds = 0.04 s, dt = 0.02 s stable; ds = 0.2 s or dt = 0.05 s
  // grow into a 5 Hz limit cycle or diverge). Refused otherwise.
  const double ds = (model->s[2] - model->s[1]) * 2.0 * model->time_unit;  // dtau in seconds
  const auto& air = m.cushion->craft.air;
  for (const auto& cell : m.cushion->cells) {
    if (!std::isfinite(air.polytropic_n) || !(cell.deck_height > 0.0) || !(cell.p0 > 0.0)) continue;
    const double omega_a = std::sqrt(air.polytropic_n * c.fluid.g * (air.p_atm + cell.p0) / (cell.p0 * cell.deck_height));
    if (omega_a * ds > 1.0)
      throw core::InputError(q.kernel_table, "times", "the kernel step dtau = " + core::check::number(ds) +
                                                          " s does not resolve the cushion's air spring (" +
                                                          core::check::number(omega_a) + " rad/s): tabulate with dtau <= " +
                                                          core::check::number(1.0 / omega_a / model->time_unit) +
                                                          " (units of sqrt(a/g))");
  }
  if (q.dt > 0.5 * ds * (1.0 + 1e-9))
    throw core::InputError("--dt", "dt", "cushion-generated waves need dt <= half the kernel step, " +
                                              core::check::number(0.5 * ds) + " s");
  return model;
}

// The heave natural frequency estimate of the constant coefficients when the wave has none:
// the air spring n g (p_a + p0) / (p0 h_c) of a cushion (docs/cushion.md check 2.6-1), else
// C33 / m.
double natural_omega(const RaoResult& r) {
  if (r.cushion && !r.cushion->craft.cells.empty()) {
    const auto& cell = r.cushion->craft.cells[0];
    const auto& st = r.cushion->equilibrium.cells[0];
    const double n = std::isfinite(r.cushion->craft.air.polytropic_n) ? r.cushion->craft.air.polytropic_n : 1.4;
    const double hc = st.volume / cell.area();
    if (st.pressure > 0.0 && hc > 0.0)
      return std::sqrt(n * r.input.fluid.g * (r.cushion->craft.air.p_atm + st.pressure) / (st.pressure * hc));
  }
  const double c33 = r.system.restoring(2, 2), m = r.system.mass(0, 0);
  return c33 > 0.0 && m > 0.0 ? std::sqrt(c33 / m) : 1.0;
}

}  // namespace

namespace {

// The craft's half of the set-up, which does not depend on the wave train unless it is regular
// (then solve() runs at the wave itself and the strip exciting force is added in finish()).
struct CraftSetup {
  timedomain::CraftModel model;  // calm water, equilibrium loads in place
  ConditionResult condition;     // the solve() condition at the run's speed
  std::vector<std::string> warnings, cell_names, seal_names;
};

CraftSetup setup_craft(const RaoCase& c, const SimulationRequest& q) {
  validate(q);
  const bool has_hull = c.has_hull();
  if (!has_hull && !c.cushion) throw core::InputError(c.path, "hull", "nothing to simulate: the case has no hull and no [cushion]");
  CraftSetup out;
  if (c.foils) out.warnings.push_back("the time-domain model has no foils: the case's [foils] are left out");

  // One solve() at the run's speed: at the regular wave itself, or at a frequency whose encounter
  // frequency in beam seas (omega_e = omega) is the constant coefficients' one.
  RaoCase one = c;
  one.speeds = {q.speed};
  one.formats = {"csv"};
  one.points.clear();
  one.loads.reset();
  const bool regular = q.wave.kind == WaveTrain::Kind::Regular;
  if (regular) {
    one.headings = {q.heading};
    one.omegas = {2.0 * core::kPi / q.wave.period};
    one.wave_amplitude = 0.5 * q.wave.height;
    one.wave_slope = 0.0;
  } else {
    one.headings = {0.5 * core::kPi};
    one.omegas = {q.constant_omega.value_or(1.0)};
  }
  SolveOptions so;
  so.threads = q.threads;
  RaoResult r = solve(one, so);
  if (!regular && !q.constant_omega) {
    one.omegas = {natural_omega(r)};
    r = solve(one, so);
  }
  const ConditionResult* coeff = &r.conditions.front();
  RaoResult r_const;
  if (regular && q.constant_omega) {  // coefficients at another encounter frequency than the wave's
    RaoCase at = one;
    at.headings = {0.5 * core::kPi};
    at.omegas = {*q.constant_omega};
    r_const = solve(at, so);
    coeff = &r_const.conditions.front();
  }
  for (const auto& w : r.warnings) out.warnings.push_back(w);

  std::vector<std::string> notes;
  const hullgen::Hull hull = has_hull ? load_hull(one, notes) : hullgen::Hull{};
  timedomain::CraftModel m = craft_model(c, r, *coeff, has_hull ? &hull : nullptr, q.speed);
  if (q.memory == "cummins" && has_hull) {
    // The zero-speed strip coefficients on 0.1 to 10 rad/s (docs/theory/radiation_memory.md 4-5:
    // STF's forward-speed coefficients hold U^2 / omega^2 terms no causal kernel represents).
    RaoCase grid = one;
    grid.speeds = {0.0};
    grid.headings = {0.5 * core::kPi};
    grid.omegas.clear();
    for (int j = 1; j <= kMemoryFrequencies; ++j) grid.omegas.push_back(0.1 * j);
    use_radiation_memory(m, solve(grid, so), *coeff);
  }
  if (m.cushion) m.cushion->one_sided_seals = q.one_sided_seals;
  m.course_period = q.course_keeping_period;
  if (!q.kernel_table.empty()) m.vehicle_waves = vehicle_waves(c, m, q);
  const double length = m.x_bow - m.x_stern;
  const timedomain::BalanceReport bal = timedomain::balance(m, std::max(length, 1.0));
  if (bal.moment > 1e-6 || bal.force > 1e-6)
    out.warnings.push_back("the equilibrium leaves a residual load (" + core::csv_number(bal.force) + " W, " +
                           core::csv_number(bal.moment) + " W L): held by a constant load, as seed 000 holds its initial moments");
  if (bal.flow > 1e-6)
    out.warnings.push_back("the equilibrium's flow balance is closed by a constant flow of " + core::csv_number(bal.flow) +
                           " of the fan flow");
  if (r.cushion) {
    for (const auto& cell : r.cushion->craft.cells) out.cell_names.push_back(cell.name);
    for (const auto& s : r.cushion->craft.seals) out.seal_names.push_back(s.name);
  }
  out.condition = r.conditions.front();
  out.model = std::move(m);
  return out;
}

// The run's half: the wave train along the track (and for a regular wave the strip theory's
// exciting force beyond the instantaneous Froude-Krylov force) and the run options.
PreparedSimulation finish(const CraftSetup& craft, const RaoCase& c, const SimulationRequest& q) {
  PreparedSimulation prep;
  SimulationResult& out = prep.result;
  out.warnings = craft.warnings;
  timedomain::CraftModel m = craft.model;
  const double length = m.x_bow - m.x_stern;
  const ConditionResult& k = craft.condition;
  double end = q.start_time + q.duration;
  m.wave = wave_field(c, q, length, k.forces.omega_e, out.warnings, end);
  if (end - q.start_time < q.dt)
    throw core::InputError("simulate", "start_time", "the craft is in the crater's near field before the start");
  if (q.wave.kind == WaveTrain::Kind::Regular) {
    // Ramped like the wave (e^{i |omega_e| t}, crest at G at t = 0).
    timedomain::LinearExcitation x;
    x.force = excitation_correction(m, k);
    x.omega = std::abs(k.forces.omega_e);
    x.amplitude = 0.5 * q.wave.height;
    m.excitation.push_back(x);
    const auto waves = std::static_pointer_cast<const timedomain::ComponentWaves>(m.wave);
    m.excitation_ramp = [waves](double t) { return waves->ramp(t); };
  } else if (c.has_hull() && q.wave.kind != WaveTrain::Kind::Calm) {
    out.warnings.push_back("the sidehulls' wave force is the long-wave Froude-Krylov force on the instantaneous sections: the strip theory's diffraction correction is applied to regular waves only");
  }
  timedomain::RunOptions o;
  o.start = q.start_time;
  o.duration = end - q.start_time;
  o.dt = q.dt;
  o.integrator = q.integrator;
  o.cell_names = craft.cell_names;
  o.seal_names = craft.seal_names;
  prep.model = std::move(m);
  prep.options = std::move(o);
  return prep;
}

SimulationResult run_prepared(PreparedSimulation prep) {
  SimulationResult out = std::move(prep.result);
  timedomain::RunOutput run = timedomain::run(prep.model, prep.options);
  out.columns = std::move(run.columns);
  out.rows = std::move(run.rows);
  out.events = std::move(run.events);
  return out;
}

}  // namespace

PreparedSimulation prepare_simulation(const RaoCase& c, const SimulationRequest& q) {
  return finish(setup_craft(c, q), c, q);
}

SimulationResult simulate(const RaoCase& c, const SimulationRequest& q) { return run_prepared(prepare_simulation(c, q)); }

// One craft set-up per speed and set-up options; the first run of a key builds it while the
// others of that key wait on its future.
struct SimulationSession::Impl {
  RaoCase c;
  std::mutex mutex;
  using Key = std::tuple<double, std::string, std::optional<double>, bool, double, std::string>;
  std::map<Key, std::shared_future<std::shared_ptr<const CraftSetup>>> setups;
};

SimulationSession::SimulationSession(RaoCase c) : impl_(std::make_shared<Impl>()) { impl_->c = std::move(c); }

SimulationResult SimulationSession::run(const SimulationRequest& q) const {
  if (q.wave.kind == WaveTrain::Kind::Regular) return simulate(impl_->c, q);  // solve() at the wave
  validate(q);
  const Impl::Key key{q.speed, q.memory, q.constant_omega, q.one_sided_seals, q.course_keeping_period, q.kernel_table};
  std::promise<std::shared_ptr<const CraftSetup>> promise;
  std::shared_future<std::shared_ptr<const CraftSetup>> future;
  bool build = false;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto it = impl_->setups.find(key);
    if (it == impl_->setups.end()) {
      future = promise.get_future().share();
      impl_->setups.emplace(key, future);
      build = true;
    } else {
      future = it->second;
    }
  }
  if (build) {
    try {
      promise.set_value(std::make_shared<const CraftSetup>(setup_craft(impl_->c, q)));
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return run_prepared(finish(*future.get(), impl_->c, q));
}

}  // namespace seakeep::seakeeping
