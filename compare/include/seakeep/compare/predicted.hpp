// The predictions of `seakeep compare`: the output directory of `seakeep rao CASE.toml -o DIR`
// (docs/case_file.md, Outputs): rao.csv, and when present coefficients.csv, excitation.csv; the
// model's dimensions from hydrostatics.json (length_waterline, volume, rho, g, restoring).
#pragma once

#include <complex>
#include <map>
#include <string>
#include <vector>

#include "seakeep/compare/normalisation.hpp"

namespace seakeep::compare {

// One speed and heading: every quantity on the same wave-frequency grid (ascending omega).
struct PredictedCondition {
  double speed = 0.0;    // m/s
  double heading = 0.0;  // rad
  std::vector<double> omega, omega_e;
  std::vector<bool> clipped;  // rao.csv 'clipped': omega_e outside the sectional database
  // Quantity::name() -> SI complex value per omega: RAO per unit wave amplitude (m/m, rad/m),
  // added mass and damping (real), exciting force per unit wave amplitude; phases lead, crest at O.
  std::map<std::string, std::vector<std::complex<double>>> values;
};

struct PredictedSet {
  std::string directory;
  ModelDimensions dims;
  std::vector<PredictedCondition> conditions;
};

// Throws InputError naming the file, line and field of anything missing or malformed.
PredictedSet read_predicted(const std::string& directory);

}  // namespace seakeep::compare
