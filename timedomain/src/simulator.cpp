#include "seakeep/timedomain/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <boost/numeric/odeint.hpp>

#include "seakeep/core/error.hpp"
#include "seakeep/core/number_format.hpp"

namespace seakeep::timedomain {

namespace {

using State = std::vector<double>;
namespace odeint = boost::numeric::odeint;

std::vector<std::string> columns(const CraftModel& m) {
  std::vector<std::string> c{"t", "surge", "sway", "heave", "roll", "pitch", "yaw", "u", "v", "w", "roll_rate",
                             "pitch_rate", "yaw_rate", "accel_z", "wave_bow", "wave_cg", "wave_stern"};
  if (m.hulls) c.push_back("keel_immersion");
  if (m.cushion) {
    for (std::size_t i = 0; i < m.cushion->cells.size(); ++i)
      c.push_back(i == 0 ? "cushion_pressure" : "cushion_pressure_" + std::to_string(i + 1));
    for (const char* s : {"fan_flow", "leakage_flow", "wet_deck_clearance", "seal_lift_off"}) c.push_back(s);
  }
  return c;
}

// Transitions of a condition between output steps, reported once each way.
struct Flag {
  bool on = false;
  void update(bool now, double t, const std::string& starts, const std::string& ends, RunOutput& out, std::size_t cap) {
    if (now == on) return;
    on = now;
    if (out.events.size() < cap)
      out.events.push_back("t = " + core::csv_number(t) + " s: " + (now ? starts : ends));
    else if (out.events.size() == cap)
      out.events.push_back("... further events not listed");
  }
};

class Recorder {
 public:
  Recorder(const CraftModel& m, const RunOptions& o, RunOutput& out, const strip::MemoryConvolution* memory,
           const WaveField* cushion_wave)
      : m_(m), o_(o), out_(out), memory_(memory), cushion_wave_(cushion_wave) {
    if (m.cushion) {
      seals_.resize(m.cushion->seals.size());
      collapse_.resize(m.cushion->cells.size());
    }
  }
  void operator()(const State& y, double t) {
    State dy;
    Evaluation e;
    derivatives(m_, y, dy, t, &e, memory_, cushion_wave_);
    const Mat3 r = rotation(y[9], y[10], y[11]);
    const Vec3 x_g(y[6], y[7], y[8]);
    const auto wave_at = [&](double x) {
      const Vec3 p = x_g + r * Vec3(x, 0.0, -m_.z_g);
      return m_.wave->elevation(p(0), p(1), t);
    };
    std::vector<double> row{t, y[6] - m_.speed * t, y[7], y[8] - m_.z_g, y[9], y[10], y[11], y[0], y[1], y[2], y[3], y[4], y[5],
                            e.acceleration(2), wave_at(m_.x_bow), m_.wave->elevation(y[6], y[7], t), wave_at(m_.x_stern)};
    const std::size_t cap = o_.max_events;
    if (m_.hulls) {
      row.push_back(e.hull.min_keel_immersion);
      keel_.update(e.hull.min_keel_immersion < 0.0, t, "sidehull keel out of the water", "sidehull keels immersed again", out_, cap);
    }
    if (m_.cushion) {
      for (std::size_t i = 0; i < m_.cushion->cells.size(); ++i) {
        const double p = y[kBodyStates + i];
        row.push_back(p);
        collapse_[i].update(p <= 0.0, t, "cushion collapse (p <= 0) in cell " + name(o_.cell_names, i),
                            "cushion pressure restored in cell " + name(o_.cell_names, i), out_, cap);
      }
      row.push_back(e.cushion.fan_flow);
      row.push_back(e.leakage_flow);
      row.push_back(e.cushion.min_clearance);
      row.push_back(e.cushion.seals_lifted);
      for (std::size_t j = 0; j < seals_.size(); ++j)
        seals_[j].update(e.cushion.seal_lifted[j] != 0, t, "seal " + name(o_.seal_names, j) + " lift-off",
                         "seal " + name(o_.seal_names, j) + " contact", out_, cap);
      if (std::isfinite(e.cushion.min_hemline_gap))
        gap_.update(e.cushion.min_hemline_gap <= 0.0, t, "skirt hemline gap closed", "skirt hemline gap open again", out_, cap);
      deck_.update(e.cushion.min_clearance < 0.0, t, "wet-deck impact (water above the wet deck)", "wet deck clear", out_, cap);
    }
    out_.rows.push_back(std::move(row));
  }

 private:
  static std::string name(const std::vector<std::string>& names, std::size_t i) {
    return i < names.size() && !names[i].empty() ? "'" + names[i] + "'" : std::to_string(i + 1);
  }
  const CraftModel& m_;
  const RunOptions& o_;
  RunOutput& out_;
  const strip::MemoryConvolution* memory_;
  const WaveField* cushion_wave_;
  std::vector<Flag> seals_, collapse_;
  Flag gap_, deck_, keel_;
};

}  // namespace

RunOutput run(const CraftModel& m, const RunOptions& o) {
  if (!(o.dt > 0.0) || !std::isfinite(o.dt)) throw core::InputError("simulate", "dt", "must be positive");
  if (!(o.duration > 0.0) || !std::isfinite(o.duration)) throw core::InputError("simulate", "duration", "must be positive");
  const double steps = std::floor(o.duration / o.dt * (1.0 + 1e-12));
  if (steps < 1.0 || steps > 1e8)
    throw core::InputError("simulate", "dt", "duration / dt gives " + core::csv_number(steps) + " steps (1 to 1e8 allowed)");
  if (!(o.start >= 0.0) || !std::isfinite(o.start)) throw core::InputError("simulate", "start", "must be >= 0");
  std::vector<double> times;
  for (long j = 0; j <= static_cast<long>(steps); ++j) times.push_back(o.start + static_cast<double>(j) * o.dt);
  RunOutput out;
  out.columns = columns(m);
  long calls = 0;
  // Radiation memory: the convolution's history takes the velocity of every accepted step; the
  // stages in between see it through MemoryConvolution::force at their own time and velocity.
  std::optional<strip::MemoryConvolution> conv;
  if (m.memory) conv.emplace(*m.memory);
  const strip::MemoryConvolution* mem = conv ? &*conv : nullptr;
  // Cushion-generated waves: the convolution's track and pressures are those of the accepted steps.
  std::optional<VehicleWaveHistory> track;
  std::optional<CushionWaveField> surface;
  if (m.vehicle_waves && m.cushion) {
    track.emplace(m.cushion->cells.size());
    surface.emplace(*m.wave, *m.vehicle_waves, *track);
  }
  const WaveField* cushion_wave = surface ? &*surface : nullptr;
  const auto accept = [&](const State& y, double t) {
    if (conv) conv->push(t, seakeeping_velocity(m, y));
    if (track) {
      track->push(t, y[6], y[7], y[11], y.data() + kBodyStates);
      surface->update(t, y[6], y[7], y[11]);
    }
  };
  const auto system = [&](const State& y, State& dy, double t) {
    ++calls;
    derivatives(m, y, dy, t, nullptr, mem, cushion_wave);
  };
  State y = equilibrium_state(m);
  y[6] = m.speed * o.start;
  Recorder rec(m, o, out, mem, cushion_wave);
  accept(y, times.front());
  rec(y, times.front());
  if (o.integrator == "dopri5") {
    // odeint's integrate_times loop for dense-output steppers (the last step ends at the last
    // time), with the accepted steps exposed: outputs inside a step are taken before its end is
    // pushed, so force() is never asked for a time before the last pushed one.
    // With memory the steps are at most the kernel's: the history is linear between accepted
    // points, which errs by (omega h)^2 / 8 for steps h (docs/theory/radiation_memory.md 3).
    const double max_dt = m.memory ? m.memory->dt : 0.0;  // 0: no limit
    auto st = odeint::make_dense_output(o.absolute_tolerance, o.relative_tolerance, max_dt, odeint::runge_kutta_dopri5<State>());
    st.initialize(y, times.front(), o.dt);
    const double t_end = times.back();
    std::size_t next = 1;
    State x(y.size());
    while (next < times.size()) {
      if (st.current_time() + st.current_time_step() > t_end) st.initialize(st.current_state(), st.current_time(), t_end - st.current_time());
      st.do_step(system);
      const double t_new = st.current_time();
      while (next < times.size() && times[next] <= t_new * (1.0 + 1e-14) + 1e-300) {
        st.calc_state(times[next], x);
        rec(x, times[next]);
        ++next;
      }
      accept(st.current_state(), t_new);
    }
  } else if (o.integrator == "rk4") {
    odeint::runge_kutta4<State> st;
    for (std::size_t j = 1; j < times.size(); ++j) {
      st.do_step(system, y, times[j - 1], times[j] - times[j - 1]);
      rec(y, times[j]);
      accept(y, times[j]);
    }
  } else {
    throw core::InputError("simulate", "integrator", "'" + o.integrator + "' is not one of dopri5, rk4");
  }
  out.evaluations = calls;
  return out;
}

}  // namespace seakeep::timedomain
