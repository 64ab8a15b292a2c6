// Time-domain simulation of a craft through a wave train (issue 18; docs/simulation.md): the
// request, the result and simulate(). Large motions: the nonlinear model of the timedomain part
// (rigid body with Euler angles, cushion continuity, seals, sidehull buoyancy on the wetted
// sections, radiation memory from the strip coefficients).
#pragma once

#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "seakeep/seakeeping/rao_case.hpp"

namespace seakeep::seakeeping {

// The incident waves along the craft's track (earth axes, z up; heading 180 deg = head seas,
// docs/conventions.md). Elevations in m, times in s from the start of the run.
struct WaveTrain {
  enum class Kind { Calm, Regular, Solitary, Explosion, Irregular };
  Kind kind = Kind::Calm;
  // Regular: wave height H = 2 zeta_a and absolute period; switched on over ramp_cycles encounter
  // periods (seed 000's exponential ramp; 0 = no ramp).
  double height = 0.0, period = 0.0;
  double ramp_cycles = 3.0;
  // Water depth (solitary, explosion; infinity = deep water).
  double depth = std::numeric_limits<double>::infinity();
  // Solitary: height above the still water; its crest passes the CG at crest_time.
  double crest_time = 0.0;
  // Explosion: yield (kt TNT), stand-off from the burst to the CG at t = 0, burst depth (below the
  // surface, negative; unset: the correlations' default), waves/explosion.hpp.
  double yield_kt = 0.0, range = 0.0;
  std::optional<double> burst_depth;
  // Irregular: spectrum name as `seakeep waves spectrum --type`, significant height, peak period,
  // JONSWAP gamma, random seed (the same seed gives the same record on every machine).
  std::string spectrum = "jonswap";
  double hs = 0.0, tp = 0.0, gamma = 3.3;
  unsigned seed = 1;
};

// An explosion run ends when a point of the craft comes within this many crater radii of the
// burst (a warning says so): nearer, the waves break and the linear field does not hold.
inline constexpr double kNearFieldRadii = 2.0;

struct SimulationRequest {
  WaveTrain wave;
  double speed = 0.0;                 // m/s, the calm-water speed held by the thrust model
  double heading = std::numbers::pi;  // rad, wave heading relative to the craft's course
  double duration = 100.0;            // s, simulated from start_time
  // s: time of the first row on the waves' clock (the explosion's burst is t = 0; a regular wave's
  // ramp starts at t = 0): the craft starts there at its calm-water equilibrium.
  double start_time = 0.0;
  double dt = 0.05;                   // s: the output step, and the step of the fixed-step scheme
  std::string integrator = "dopri5";  // "dopri5" (adaptive Dormand-Prince) | "rk4" (fixed dt, seed 000)
  std::string memory = "cummins";     // "cummins" (retardation functions) | "constant" (seed 000's
                                      // frequency-independent coefficients)
  std::optional<double> constant_omega;  // rad/s, encounter frequency of the constant coefficients
                                         // (unset: the regular wave's, else the heave natural one)
  int threads = 0;                    // for the set-up work (section database); 0 = all
  // Touching seals: one-sided imprints (true, seed 000) or the frequency-domain model's linear
  // imprint with the case's imprint_factor (false; for checks against the RAOs).
  bool one_sided_seals = true;
  // Course keeping: a PD autopilot on the yaw angle with this natural period [s] (damping ratio
  // 0.7), standing in for the waterjets' steering; 0 = free yaw as in the frequency domain.
  double course_keeping_period = 20.0;
  // Cushion-generated waves (seed 001): a `seakeep kernel tabulate` table whose patch is the
  // cells' shape (half-length a = cell length / 2, beta = beam / length) on the convolution times
  // (docs/simulation.md "Cushion-generated waves"); empty = none.
  std::string kernel_table;
};

// One row per output step. Columns (SI; docs/simulation.md lists them all): "t" first, then at
// least "surge","sway","heave" (m, at G, from the calm-water equilibrium; heave up), "roll",
// "pitch","yaw" (rad), "accel_z" (m/s^2, vertical acceleration at G), "wave_bow","wave_cg",
// "wave_stern" (m, incident elevation); cushion craft add "cushion_pressure" (Pa, gauge; cells
// beyond the first "cushion_pressure_2", ...), "fan_flow", "leakage_flow" (m^3/s),
// "wet_deck_clearance" (m, smallest air gap between wet deck and water; < 0 is an impact) and
// "seal_lift_off" (count of seals off the water).
struct SimulationResult {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> events;    // seal contact, gap closure, cushion collapse, with times
  std::vector<std::string> warnings;
  // The values of one column; std::out_of_range naming the column when it is absent.
  std::vector<double> column(const std::string& name) const;
};

// Throws core::InputError for a request the case cannot run (no cushion and no hull, dt <= 0, ...).
SimulationResult simulate(const RaoCase& c, const SimulationRequest& request);

// Many runs of one case (the envelope study, parallel over runs): the craft's set-up (solve(),
// the radiation memory, the equilibrium) is built once per speed and set-up options and shared;
// each run adds its own wave train. run() gives simulate()'s result, and is thread-safe.
class SimulationSession {
 public:
  explicit SimulationSession(RaoCase c);
  SimulationResult run(const SimulationRequest& request) const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace seakeep::seakeeping
