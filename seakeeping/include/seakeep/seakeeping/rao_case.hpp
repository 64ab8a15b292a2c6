// The typed input of the seakeeping pipeline: one RAO case in SI units (metres, radians, kg,
// m/s), built by the case-file parser (case_file.hpp; every key in docs/case_file.md) or in code.
// solve() (solve.hpp) turns it into a RaoResult.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "seakeep/core/fluid.hpp"
#include "seakeep/hullgen/hull_source.hpp"
#include "seakeep/hullgen/parametric.hpp"
#include "seakeep/seakeeping/cushion_case.hpp"
#include "seakeep/seakeeping/foil_case.hpp"
#include "seakeep/seakeeping/loads_case.hpp"

namespace seakeep::seakeeping {

// Where the hull comes from: exactly one of a file, a generator or a hull built in code (none for
// an air cushion vehicle with no hull in the water). With a [cushion] the hull is the sidehulls.
struct HullSpec {
  std::optional<hullgen::HullSource> file;  // offsets or mesh (paths resolved)
  std::string generator;                    // "wigley" | "barge" | empty
  hullgen::WigleyParameters wigley;
  hullgen::BargeParameters barge;
  std::optional<hullgen::Hull> geometry;    // a hull given in code
  int stations = 0;                         // 0: the hull's own stations (a mesh: 101)
  std::string where;                        // file:line of the hull's source key, for messages
};

struct RaoCase {
  std::string path;  // names the case in messages (the case file; relative paths were resolved)

  HullSpec hull;

  // [loading]
  std::optional<double> draft;         // m above the baseline at x_ref
  std::optional<double> displacement;  // kg (then the floating position is solved)
  std::optional<double> lcg;           // m, x of G (default: LCB at the given draft)
  double trim = 0.0;                   // rad, positive bow down (with draft)
  double kg = 0.0;                     // m above the baseline
  double kxx = 0.0, kyy = 0.0, kzz = 0.0;
  // mass_distribution / [[loading.mass]]: the items (hull axes); kg, gyration, lcg and
  // displacement above then hold the values that follow from them (loads_case.hpp).
  std::optional<MassDistribution> mass_distribution;

  // [conditions]
  std::vector<double> speeds;    // m/s
  std::vector<double> headings;  // rad
  std::vector<double> omegas;    // wave frequencies, rad/s, increasing
  // Which [conditions] key gave them ("omega", "periods" or "lambda_over_L") and its file:line,
  // for the messages that refuse a frequency (empty: set in code).
  std::string frequency_key = "omega", frequency_where;
  double wave_amplitude = 1.0;   // m, for amplitude-dependent terms
  double wave_slope = 0.0;       // k zeta_a; when > 0 it sets zeta_a per frequency instead

  core::Fluid fluid;  // [fluid]

  // [sections] / [strip] / [damping]
  int segments = 32;
  bool plain_scheme = false;
  int frequencies = 64;          // size of the sectional database's encounter-frequency grid
  bool transom_terms = true;
  bool speed_terms = true;
  double roll_damping_fraction = 0.0;  // fraction of critical roll damping added
  double roll_linear = 0.0;            // N m s/rad, user B1 about G
  double roll_quadratic = 0.0;         // N m s^2/rad^2, user B2 (equivalent-linearised)
  bool ikeda = false;                  // Ikeda's viscous components (docs/theory/strip.md 5)
  double bilge_keel_breadth = 0.0;     // m, one keel
  double bilge_keel_x_aft = 0.0, bilge_keel_x_fore = 0.0;  // m, hull axes
  double viscosity = 1.1883e-6;        // m^2/s
  bool lift_kappa_seaway = false;      // SEAWAY's smooth kappa fit instead of Ikeda's steps
  double iteration_relaxation = 0.5;
  int iteration_max = 30;
  double iteration_tolerance = 1e-3;   // relative change of the roll amplitude (and 1e-4 rad absolute)

  // [external]: the user's linear damping and stiffness (moorings, dampers) about O, modes
  // surge..yaw, SI (N/m, N s/m, N m/rad, ...)
  std::array<std::array<double, 6>, 6> external_damping{}, external_stiffness{};

  // [output]
  std::vector<std::string> formats{"csv", "json"};  // names of output_formats.hpp
  // [output] added_resistance: the method of the `raw` and `sigma_aw` columns (strip/added_resistance.hpp).
  std::string added_resistance_method = "combined";
  // Points for local motions, hull axes: x from the file's origin, y to port, z above baseline [m].
  std::vector<std::array<double, 3>> points;
  std::optional<LoadsRequest> loads;  // [output] loads: sectional loads at cuts (loads.csv)
  // [output] point_thresholds: Ochi's (1964) event thresholds at points, for `seakeep stats` run
  // from the case (docs/seaways.md): freeboard [m] (deck wetness), keel submergence [m] and
  // threshold relative velocity [m/s] (slamming; absent: 0.093 sqrt(g L), L the waterline length).
  struct PointThresholds {
    int point = 0;  // 1-based index into points
    std::optional<double> freeboard, keel_submergence, slam_velocity;
  };
  std::vector<PointThresholds> point_thresholds;

  std::optional<FoilCase> foils;  // [foils] (foil_case.hpp)
  std::optional<CushionCase> cushion;  // [cushion] (cushion_case.hpp)

  bool has_hull() const { return hull.file || !hull.generator.empty() || hull.geometry; }
};

}  // namespace seakeep::seakeeping
