#include "seakeep/seakeeping/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>

#include <Eigen/Eigenvalues>

#include "condition_solve.hpp"
#include "cushion_setup.hpp"
#include "demihull_pair.hpp"
#include "load_hull.hpp"
#include "loads_setup.hpp"
#include "seakeep/seakeeping/hull_to_strip.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/core/number_format.hpp"
#include "seakeep/core/parallel.hpp"
#include "seakeep/hullgen/offsets_file.hpp"
#include "seakeep/hullgen/sections.hpp"
#include "seakeep/seakeeping/frequency_grid.hpp"

namespace seakeep::seakeeping {

namespace {

using clock = std::chrono::steady_clock;

// G above O: from the baseline, or for a craft with no hull in the water from the calm surface.
double g_above_o(const RaoCase& c, const RaoResult& r, bool hull) { return hull ? c.kg - r.position.waterline_z(r.x_g) : c.kg; }

strip::MotionSystem motion_system(const RaoCase& c, const hullgen::Hull* hull, const RaoResult& r) {
  strip::MotionSystem system;
  const double zg = g_above_o(c, r, hull != nullptr);
  const double mass = c.cushion ? c.cushion->mass : r.hydrostatics.displacement + foil_mass(c);
  system.mass = strip::mass_matrix({mass, zg, c.kxx, c.kyy, c.kzz, 0.0});
  if (auto items = distribution_mass_matrix(c, r, c.kg - zg)) system.mass = *items;  // products of inertia included
  if (hull) system.restoring = hullgen::restoring_matrix(*hull, r.position, c.fluid.rho, c.fluid.g, c.kg, r.x_g);
  if (c.cushion) {
    // A cushion craft floats mostly on air: the gravity terms -W zG take its weight, not rho g V
    // (docs/cushion.md, "Sidehulls"); restoring_matrix wrote -rho g V zG.
    const double w = c.cushion->mass * c.fluid.g, buoyancy = r.hydrostatics.volume * c.fluid.rho * c.fluid.g;
    system.restoring(3, 3) += (buoyancy - w) * zg;
    system.restoring(4, 4) += (buoyancy - w) * zg;
  }
  system.roll_damping_fraction = c.roll_damping_fraction;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      system.external_damping(i, j) = c.external_damping[i][j];
      system.external_stiffness(i, j) = c.external_stiffness[i][j];
    }
  return system;
}

// The cushion's extent along x: the length scale of a craft with no hull in the water.
double cushion_length(const CushionRun& run) {
  double lo = 0.0, hi = 0.0;
  for (std::size_t i = 0; i < run.craft.cells.size(); ++i) {
    lo = i == 0 ? run.craft.cells[i].x_min() : std::min(lo, run.craft.cells[i].x_min());
    hi = i == 0 ? run.craft.cells[i].x_max() : std::max(hi, run.craft.cells[i].x_max());
  }
  return hi - lo;
}

// Local motions at a point (x, y, z) about O (docs/theory/strip.md 0.2): displacement
// (eta1 + z eta5 - y eta6, eta2 - z eta4 + x eta6, eta3 + y eta4 - x eta5), the vertical motion
// relative to the local incident wave (conjugated for omega_e < 0 like the motions), and the
// accelerations -omega_e^2 times the displacements.
PointKinematics point_kinematics(const ConditionResult& k, double x, double y, double z) {
  const auto& e = k.motion.motion;
  const double we = std::abs(k.forces.omega_e), kw = k.forces.wavenumber;
  const std::complex<double> d[3] = {e(0) + z * e(4) - y * e(5), e(1) - z * e(3) + x * e(5), e(2) + y * e(3) - x * e(4)};
  std::complex<double> wave = std::exp(std::complex<double>(0.0, -kw * (x * std::cos(k.heading) + y * std::sin(k.heading))));
  if (k.forces.omega_e < 0.0) wave = std::conj(wave);
  return {d[0], d[1], d[2], d[2] - wave, -we * we * d[0], -we * we * d[1], -we * we * d[2]};
}

// Warnings of iterations that did not converge.
void convergence_warnings(const RaoCase& c, const FoilSetup& foil, RaoResult& r) {
  int failed = 0;
  for (const ConditionResult& k : r.conditions)
    if (!k.converged) ++failed;
  if (r.roll_damping && failed > 0)
    r.warnings.push_back("roll-damping iteration did not converge in " + std::to_string(c.iteration_max) + " iterations for " +
                         std::to_string(failed) + " of " + std::to_string(r.conditions.size()) +
                         " conditions (converged = 0 in roll_damping.csv)");
  if (!c.foils || !r.foils_down) return;
  for (const ConditionResult& k : r.conditions)
    if (!k.history.empty() && !k.converged)
      r.warnings.push_back("foils: the quasi-linear iteration did not converge in " + std::to_string(foil.criteria.max_iterations) +
                           " iterations at speed " + core::csv_number(k.speed) + " m/s, heading " +
                           core::csv_number(k.heading * 180.0 / core::kPi) + " deg, omega " + core::csv_number(k.omega) +
                           " rad/s (last iteration reported; see foil_iterations.csv)");
}

// Strip theory's validity per condition, flagged in ConditionResult::flags and summarised in the
// warnings (docs/case_file.md, "Validity flags"):
// - negative hull damping: B33, B44 or B55 < 0, or a negative eigenvalue of the symmetric part
//   (B + B^T)/2 (the power a harmonic motion feeds the fluid is omega^2 x^T B x / 2 >= 0 for a
//   passive body): irregular frequencies, or the speed terms beyond their range;
// - |omega_e| above resolvable_omega: the radiation problems are not resolved by the segments;
// - Fn = U/sqrt(g L) > kMaxStripFroude: strip theory's slender-body, low-speed assumptions
//   (Salvesen, Tuck & Faltinsen 1970; Faltinsen 1990, ch. 5: practical up to Fn about 0.4).
constexpr double kMaxStripFroude = 0.4;

double resolvable_omega(const RaoCase& c, const RaoResult& r);

void validity_flags(const RaoCase& c, bool has_hull, RaoResult& r) {
  if (!has_hull) return;
  const double length = r.hydrostatics.length_waterline;
  int damping = 0, froude = 0, resolution = 0;
  const double omega_max = resolvable_omega(c, r);
  const ConditionResult* first_damping = nullptr;
  double fn_max = 0.0;
  for (ConditionResult& k : r.conditions) {
    const strip::Matrix6d& b = k.forces.damping;
    const double scale = b.cwiseAbs().maxCoeff();
    bool negative = false;
    for (int i : {2, 3, 4})
      if (b(i, i) < -1e-9 * scale) {
        k.flags.push_back("negative_damping_B" + std::to_string(i + 1) + std::to_string(i + 1));
        negative = true;
      }
    if (scale > 0.0 && b.allFinite()) {
      const Eigen::SelfAdjointEigenSolver<strip::Matrix6d> eig(0.5 * (b + b.transpose()), Eigen::EigenvaluesOnly);
      if (eig.eigenvalues().minCoeff() < -1e-6 * scale) {
        k.flags.push_back("negative_damping_eigenvalue");
        negative = true;
      }
    }
    if (negative && ++damping == 1) first_damping = &k;
    if (std::abs(k.forces.omega_e) > omega_max) {
      k.flags.push_back("omega_e_beyond_section_resolution");
      ++resolution;
    }
    const double fn = length > 0.0 ? std::abs(k.speed) / std::sqrt(c.fluid.g * length) : 0.0;
    if (fn > kMaxStripFroude) {
      k.flags.push_back("froude_beyond_strip_theory");
      ++froude;
      fn_max = std::max(fn_max, fn);
    }
  }
  const std::string of = " of " + std::to_string(r.conditions.size()) + " conditions";
  if (damping > 0)
    r.warnings.push_back("negative hull damping (B33, B44 or B55 < 0, or a negative eigenvalue of (B + B^T)/2) in " +
                         std::to_string(damping) + of + ", first at speed " + core::csv_number(first_damping->speed) + " m/s, heading " +
                         core::csv_number(first_damping->heading * 180.0 / core::kPi) + " deg, omega " +
                         core::csv_number(first_damping->omega) +
                         " rad/s: the motions there are not reliable (irregular frequencies or speed terms beyond their range); "
                         "flags per condition in hydrostatics.json");
  if (resolution > 0)
    r.warnings.push_back("encounter frequency above the section solver's resolution, sqrt(pi g N/(B/2 + T)) = " +
                         core::csv_number(omega_max) + " rad/s for N = " + std::to_string(c.segments) + " segments, in " +
                         std::to_string(resolution) + of + ": raise [sections] segments (flags per condition in hydrostatics.json)");
  if (froude > 0)
    r.warnings.push_back("Froude number up to " + core::csv_number(fn_max) + " (L = " + core::csv_number(length) + " m) in " +
                         std::to_string(froude) + of + ": strip theory holds for Fn <= " + core::csv_number(kMaxStripFroude) +
                         " (Salvesen, Tuck & Faltinsen 1970; Faltinsen 1990, ch. 5); beyond it the results are outside the theory");
}

// Added resistance and drift forces of a solved condition (strip/added_resistance.hpp), from the
// station terms of its wave.
strip::MeanWaveForces condition_mean_forces(const strip::SectionDatabase& db, const ConditionResult& k,
                                            const strip::StripOptions& so, double draft, const strip::WaveCache* wave) {
  const strip::StripStationTerms terms = strip::strip_station_terms(db, k.omega, k.speed, k.heading, so, wave);
  return strip::mean_wave_forces(db, terms, k.motion.motion, k.speed, k.heading, {draft});
}

// The highest frequency the close-fit section solver resolves (Frank 1967): the wave along a
// section contour, exp(k z) with k = omega^2/g, must be sampled by at least two segments per
// wavelength (k ds <= pi, the Nyquist limit); beyond it the source strengths alias and the
// coefficients are noise and then NaN. ds is bounded above by (B/2 + T)/segments (the half-girth
// of a section inside its bounding rectangle).
double resolvable_omega(const RaoCase& c, const RaoResult& r) {
  const double ds = (0.5 * r.hydrostatics.max_beam + r.hydrostatics.draft) / c.segments;
  return std::sqrt(core::kPi / ds * c.fluid.g);
}

// The diffraction problem runs at the wave frequency omega: a wave the segments cannot resolve is
// refused. (The radiation problems run at omega_e; beyond the limit there the condition is
// flagged, validity_flags, and a non-finite result fails the run at the writers.)
void check_resolvable(const RaoCase& c, const RaoResult& r) {
  const double omega_max = resolvable_omega(c, r);
  const double ds = (0.5 * r.hydrostatics.max_beam + r.hydrostatics.draft) / c.segments;
  for (double w : c.omegas)
    if (w > omega_max)
      throw core::InputError(c.frequency_where.empty() ? c.path : c.frequency_where, "conditions." + c.frequency_key,
                             "omega = " + core::csv_number(w) + " rad/s: the wave is shorter than two of the " + std::to_string(c.segments) +
                                 " segments of a half section (" + core::csv_number(ds) +
                                 " m); the section solver resolves omega <= sqrt(pi g N/(B/2 + T)) = " + core::csv_number(omega_max) +
                                 " rad/s: raise [sections] segments or drop the frequency");
}

// kg and the radii of gyration of a file hull against its length (the case parser checks the
// generated hulls): beyond 100 L the loading is not physical (case_file.cpp, kMaxLoadingLengths).
void check_loading_scale(const RaoCase& c, double length) {
  const std::pair<const char*, double> values[] = {{"loading.kg", c.kg}, {"loading.gyration", c.kxx}, {"loading.gyration", c.kyy}, {"loading.gyration", c.kzz}};
  for (const auto& [field, v] : values)
    if (length > 0.0 && std::abs(v) > 100.0 * length)
      throw core::InputError(c.path, field, "is " + core::csv_number(v) + " m, more than 100 hull lengths (" + core::csv_number(length) +
                                                " m): not a physical loading");
}

}  // namespace

RaoResult solve(const RaoCase& c, const SolveOptions& options) {
  const std::clock_t cpu0 = std::clock();
  RaoResult r;
  r.input = c;
  const bool has_hull = c.has_hull();
  if (!has_hull && !c.cushion) throw core::InputError(c.path, "hull", "required table [hull] is missing");
  const hullgen::Hull hull = has_hull ? load_hull(c, r.notes) : hullgen::Hull{};
  const hullgen::Hull* sidehulls = has_hull ? &hull : nullptr;
  r.demihull_offset = 0.5 * hull.demihull_separation;
  r.x_ref = has_hull ? 0.5 * (hull.x_aft() + hull.x_fore()) : 0.0;
  r.position = {c.draft.value_or(0.0), c.trim, r.x_ref};
  if (c.displacement) {
    const auto [hull_displacement, hull_lcg] = hull_loading(c);  // the foils' buoyancy carries its share
    r.position = hullgen::solve_equilibrium(hull, hull_displacement, hull_lcg, c.fluid.rho, r.x_ref);
  }
  if (has_hull) r.hydrostatics = hullgen::compute_hydrostatics(hull, r.position, c.fluid.rho, c.kg);
  r.x_g = c.lcg.value_or(r.hydrostatics.lcb);
  if (c.cushion) r.cushion = cushion_setup(c, sidehulls, r.position, r.x_g);
  if (has_hull && r.cushion) r.hydrostatics = hullgen::compute_hydrostatics(hull, r.position, c.fluid.rho, c.kg);
  if (has_hull && r.hydrostatics.gmt < 0.0 && !c.cushion)
    r.warnings.push_back("negative GMt = " + core::csv_number(r.hydrostatics.gmt) +
                         " m: roll is unstable and lateral results are not meaningful; vertical-plane results stay valid");

  if (has_hull) {
    check_loading_scale(c, r.hydrostatics.length_waterline);
    check_resolvable(c, r);
  }

  strip::DatabaseOptions dbo;
  dbo.frank.segments = c.segments;
  dbo.frank.scheme = c.plain_scheme ? strip::FrankScheme::Plain : strip::FrankScheme::Default;
  dbo.frank.rho = c.fluid.rho;
  dbo.frank.g = c.fluid.g;
  dbo.threads = options.threads;
  if (options.progress) dbo.progress = [&options](int done, int total) { options.progress(done, total, "sections"); };
  FrequencyGridPolicy grid;
  grid.points = c.frequencies;
  const double length = has_hull ? r.hydrostatics.length_waterline : cushion_length(*r.cushion);
  dbo.omega_grid = database_frequency_grid(c.speeds, c.headings, c.omegas, length, c.fluid.g, grid);
  const auto t0 = clock::now();
  const std::optional<strip::SectionDatabase> db =
      has_hull ? std::optional<strip::SectionDatabase>(std::in_place, strip_stations(hull, r.position, r.x_g), dbo) : std::nullopt;
  const auto t1 = clock::now();

  r.system = motion_system(c, sidehulls, r);
  const RollDampingModel roll = has_hull ? RollDampingModel(c, hull, r.position, r.hydrostatics, r.x_g) : RollDampingModel();
  r.roll_damping = roll.active();
  strip::QuasiLinearCriteria criteria;
  criteria.relative.fill(c.iteration_tolerance);
  criteria.max_iterations = c.iteration_max;
  criteria.relaxation = c.iteration_relaxation;
  const double z_o = has_hull ? r.position.waterline_z(r.x_g) : 0.0;
  const FoilSetup foil = foil_setup(c, r.x_g, z_o, c.kg - z_o);
  r.foils_down = foil.active;
  const ConditionModel model{r.system, roll, foil, criteria, c.fluid, r.cushion.has_value()};
  strip::StripOptions so;
  so.rho = c.fluid.rho;
  so.g = c.fluid.g;
  so.transom_terms = c.transom_terms;
  so.speed_terms = c.speed_terms;
  const LoadsSetup loads = db ? loads_setup(c, *db, so, foil, z_o, r) : LoadsSetup{};
  if (c.loads && !db) throw core::InputError(c.loads->where, "output.loads", "sectional loads need a hull in the water");
  if (loads.active) r.loads = loads.run;

  for (double u : c.speeds)
    for (double mu : c.headings)
      for (double w : c.omegas) {
        ConditionResult k;
        k.speed = u;
        k.heading = mu;
        k.omega = w;
        r.conditions.push_back(std::move(k));
      }
  const bool mean_forces = std::find(c.formats.begin(), c.formats.end(), "added_resistance") != c.formats.end();
  const std::size_t waves = c.headings.size() * c.omegas.size();  // conditions of one speed
  const int total = static_cast<int>(r.conditions.size()), speeds = static_cast<int>(c.speeds.size());
  // One work item per (heading, frequency): the station data of that wave are built once and
  // shared by all speeds (both signs of sin mu, for overtaking following seas). Every condition
  // is solved into its own slot, so the result does not depend on the thread count.
  core::parallel_for(
      waves, options.threads,
      [&](std::size_t p, int) {
        strip::WaveCache cache[2];
        strip::StripStationTerms terms;  // with [output] loads: reused across speeds
        core::ForceContribution roll_term;
        for (std::size_t s = 0; s < c.speeds.size(); ++s) {
          ConditionResult& k = r.conditions[s * waves + p];
          const double kw = k.omega * k.omega / c.fluid.g, we = core::encounter_frequency(k.omega, kw, k.speed, k.heading);
          if (db) {
            strip::WaveCache& wave = cache[we < 0.0 ? 1 : 0];
            if (wave.stations.empty()) wave = db->wave_cache(kw, (we < 0.0 ? -1.0 : 1.0) * std::sin(k.heading));
            if (loads.active) {  // the same as strip_forces, keeping the station terms for the loads
              strip::strip_station_terms(*db, k.omega, k.speed, k.heading, so, &wave, terms);
              k.forces = strip::integrate_station_terms(terms);
            } else {
              k.forces = strip::strip_forces(*db, k.omega, k.speed, k.heading, so, &wave);
            }
            if (r.demihull_offset > 0.0) k.forces = demihull_pair_forces(k.forces, r.demihull_offset, k.heading);
          } else {  // no hull in the water: the cushion carries everything
            k.forces.omega = k.omega;
            k.forces.omega_e = we;
            k.forces.wavenumber = kw;
          }
          if (r.cushion) k.cushion_terms = cushion_terms(*r.cushion, k);
          k.wave_amplitude = c.wave_slope > 0.0 ? c.wave_slope / k.forces.wavenumber : c.wave_amplitude;
          solve_condition(model, k, loads.active ? &roll_term : nullptr);
          if (loads.active) condition_loads(loads, terms, r.system, r.roll_damping ? &roll_term : nullptr, k);
          if (mean_forces && db && r.demihull_offset == 0.0)
            k.mean_forces = condition_mean_forces(*db, k, so, r.hydrostatics.draft, &cache[we < 0.0 ? 1 : 0]);
          if (r.cushion) k.cushion_pressures = cushion_pressures(*r.cushion, k);
        }
      },
      options.progress ? std::function<void(std::size_t, std::size_t)>([&](std::size_t done, std::size_t) {
        options.progress(std::min(total, static_cast<int>(done) * speeds), total, "conditions");
      })
                       : std::function<void(std::size_t, std::size_t)>{});

  for (ConditionResult& k : r.conditions) {
    for (const auto& p : c.points) k.points.push_back(point_kinematics(k, p[0] - r.x_g, p[1], p[2] - z_o));
    if (r.roll_damping) k.roll_damping = roll.at(k.forces.omega_e, k.speed, k.roll_amplitude);
  }
  convergence_warnings(c, foil, r);
  validity_flags(c, has_hull, r);
  const auto t2 = clock::now();
  r.seconds_database = std::chrono::duration<double>(t1 - t0).count();
  r.seconds_solve = std::chrono::duration<double>(t2 - t1).count();
  r.cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return r;
}

}  // namespace seakeep::seakeeping
