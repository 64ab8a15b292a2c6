// Integration of the craft model by Boost.Odeint (docs/simulation.md "Integration"): adaptive
// Dormand-Prince 5(4) with dense output sampled at the output steps (default), or the classical
// fixed-step fourth-order Runge-Kutta of seed 000 (section 5.3) with the output step. The rows,
// their columns and the events (seal lift-off and contact, skirt gap closure, wet-deck impact,
// keel emergence, cushion collapse p <= 0) as detected at the output steps.
#pragma once

#include <string>
#include <vector>

#include "seakeep/timedomain/craft_model.hpp"

namespace seakeep::timedomain {

struct RunOptions {
  double duration = 100.0, dt = 0.05;  // s: simulated time from the start, output step
  // Time of the first row [s] on the wave field's clock: the craft is at its calm-water
  // equilibrium there, on its nominal track (X = U start).
  double start = 0.0;
  std::string integrator = "dopri5";   // "dopri5" | "rk4"
  double absolute_tolerance = 1e-8, relative_tolerance = 1e-7;  // dopri5 (per state; pressures are ~1e4 Pa)
  std::vector<std::string> cell_names, seal_names;              // for the event messages
  std::size_t max_events = 500;
};

struct RunOutput {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> events;
  long evaluations = 0;  // right-hand-side calls
};

// Throws core::InputError for an unknown integrator or dt, duration out of range.
RunOutput run(const CraftModel& m, const RunOptions& options);

}  // namespace seakeep::timedomain
