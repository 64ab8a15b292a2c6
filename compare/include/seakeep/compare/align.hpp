// Alignment of measured curves with predictions (docs/compare.md): both are brought to the
// canonical, scale-free form (normalisation.hpp), conditions are matched by Froude number and
// heading, predictions are interpolated linearly in omega sqrt(L/g) at the measured points
// (amplitude and unwrapped phase separately), and everything is presented in the measured file's
// own abscissa and normalisation, at model scale or (on request) Froude-scaled to full scale.
// Points outside the predicted frequency range are refused, or dropped and listed on request:
// never extrapolated.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "seakeep/compare/measured.hpp"
#include "seakeep/compare/predicted.hpp"

namespace seakeep::compare {

struct AlignOptions {
  bool drop_outside = false;          // drop (and list) measured points outside the predicted range
  bool full_scale = false;            // present at full scale: Froude scaling by the file's @scale
  double froude_tolerance = 0.005;    // |Fn_predicted - Fn_measured| accepted as the same condition
  double heading_tolerance_deg = 0.5;
};

struct AlignedPoint {
  long line = 0;  // in the measured file
  double x = 0.0, measured = 0.0, predicted = 0.0;            // presentation units
  std::optional<double> measured_phase, predicted_phase;      // degrees, lead, crest at O
};

struct AlignedCurve {
  std::string case_name, column, quantity;
  XKind x_kind = XKind::Omega;
  Norm norm = Norm::MPerM;
  bool has_phase = false;
  double froude = 0.0, heading_deg = 0.0;
  double speed = 0.0;  // m/s at the presentation scale
  std::string x_label, y_label;
  std::vector<AlignedPoint> points;       // measured order
  std::vector<long> outside_lines;        // dropped points (drop_outside)
  std::vector<double> curve_x, curve_y, curve_phase;  // the prediction on its own grid, presentation units
};

struct Alignment {
  std::vector<AlignedCurve> curves;
  std::vector<std::string> notes;  // dimensions taken from the prediction, scales
};

// Throws InputError naming the measured file, line and column when a curve cannot be aligned.
Alignment align(const MeasuredFile& measured, const PredictedSet& predicted, const AlignOptions& options);

}  // namespace seakeep::compare
