// Agreement metrics of one aligned curve (docs/compare.md, Metrics), in the curve's presentation
// units. With m_i measured, p_i predicted at the n measured points and M = max_i |m_i|:
//   rms_error_rel = sqrt(sum (p_i - m_i)^2 / n) / M,   max_error_rel = max |p_i - m_i| / M;
//   peak: the measured peak is the point of largest |m_i|, the predicted peak the largest |p| over
//   the measured abscissa range (the prediction's own grid points inside it and the interpolated
//   values at the measured points); peak_x_shift = x_peak_predicted - x_peak_measured,
//   peak_ratio = |p|_peak / M; both need at least three points and are flagged when the measured
//   peak is the first or last point (not resolved);
//   phase errors: wrap(phi_p - phi_m) to (-180, 180] degrees, RMS, mean and largest magnitude.
#pragma once

#include <optional>

#include "seakeep/compare/align.hpp"

namespace seakeep::compare {

struct CurveMetrics {
  int points = 0, outside = 0;
  double measured_peak = 0.0;
  double rms_error_rel = 0.0, max_error_rel = 0.0;
  std::optional<double> peak_x_measured, peak_x_predicted, peak_x_shift, peak_ratio;
  bool peak_at_edge = false;
  std::optional<double> phase_rms_error_deg, phase_mean_error_deg, phase_max_error_deg;
  int phase_points = 0;
};

CurveMetrics compute_metrics(const AlignedCurve& curve);

}  // namespace seakeep::compare
