// The measured-data file of `seakeep compare` (format seakeep-measured 1, docs/compare.md):
// '@key = value' metadata lines (model dimensions, scale, fluid), one header naming the
// condition columns (froude or speed, heading), one or more abscissa columns (omega, omega_e,
// period, lambda_over_L, omega_sqrt_L_over_g, omega_e_sqrt_L_over_g) and quantity columns
// 'name[normalisation]' with optional 'name_phase[convention]'; '#' comments; empty cells are
// values not measured. Every problem is refused with file, line and field.
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "seakeep/compare/normalisation.hpp"

namespace seakeep::compare {

struct MeasuredPoint {
  long line = 0;
  double x = 0.0;                // as in the file (the curve's XKind)
  double value = 0.0;            // as in the file (the curve's Norm)
  std::optional<double> phase;   // as in the file (the curve's PhaseNorm)
};

struct MeasuredCurve {
  std::string column;  // header cell, e.g. "heave[m/m]"
  Quantity quantity;
  Norm norm = Norm::MPerM;
  std::optional<PhaseNorm> phase_norm;
  XKind x_kind = XKind::Omega;
  double speed = 0.0;    // m/s at the file's (model) scale
  double froude = 0.0;   // U / sqrt(g L)
  double heading = 0.0;  // rad, docs/conventions.md (pi = head seas)
  std::vector<MeasuredPoint> points;  // file order, x strictly monotone
};

struct MeasuredMetadata {
  std::string case_name;  // @case (default: the file's stem)
  std::string source;     // @source
  std::vector<std::string> notes;  // @note, repeatable
  ModelDimensions dims;   // @length (required), @g, @rho, @volume, @c33, @c55 (0 = not given)
  double scale = 1.0;     // @scale: full-scale length / model length (Froude scaling)
};

struct MeasuredFile {
  std::string source;
  MeasuredMetadata meta;
  std::vector<MeasuredCurve> curves;  // in order of first appearance
};

MeasuredFile parse_measured(std::istream& in, const std::string& source);
MeasuredFile read_measured_file(const std::string& path);

}  // namespace seakeep::compare
