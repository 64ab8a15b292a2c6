#include "seakeep/compare/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace seakeep::compare {

CurveMetrics compute_metrics(const AlignedCurve& c) {
  CurveMetrics m;
  const auto& pts = c.points;
  m.points = static_cast<int>(pts.size());
  m.outside = static_cast<int>(c.outside_lines.size());
  if (pts.empty()) return m;
  std::size_t peak = 0;
  double sum2 = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (std::abs(pts[i].measured) > std::abs(pts[peak].measured)) peak = i;
    const double e = pts[i].predicted - pts[i].measured;
    sum2 += e * e;
    worst = std::max(worst, std::abs(e));
  }
  m.measured_peak = std::abs(pts[peak].measured);
  if (m.measured_peak > 0.0) {
    m.rms_error_rel = std::sqrt(sum2 / static_cast<double>(pts.size())) / m.measured_peak;
    m.max_error_rel = worst / m.measured_peak;
  }
  if (pts.size() >= 3) {
    double lo = pts.front().x, hi = pts.front().x;
    for (const auto& p : pts) {
      lo = std::min(lo, p.x);
      hi = std::max(hi, p.x);
    }
    double best = std::abs(pts.front().predicted), best_x = pts.front().x;
    auto consider = [&](double x, double v) {
      if (std::abs(v) > best) {
        best = std::abs(v);
        best_x = x;
      }
    };
    for (const auto& p : pts) consider(p.x, p.predicted);
    for (std::size_t k = 0; k < c.curve_x.size(); ++k)
      if (c.curve_x[k] >= lo && c.curve_x[k] <= hi) consider(c.curve_x[k], c.curve_y[k]);
    m.peak_x_measured = pts[peak].x;
    m.peak_x_predicted = best_x;
    m.peak_x_shift = best_x - pts[peak].x;
    if (m.measured_peak > 0.0) m.peak_ratio = best / m.measured_peak;
    m.peak_at_edge = pts[peak].x == lo || pts[peak].x == hi;
  }
  double s = 0.0, s2 = 0.0, big = 0.0;
  for (const auto& p : pts) {
    if (!p.measured_phase || !p.predicted_phase) continue;
    const double e = wrap_deg(*p.predicted_phase - *p.measured_phase);
    s += e;
    s2 += e * e;
    big = std::max(big, std::abs(e));
    ++m.phase_points;
  }
  if (m.phase_points > 0) {
    m.phase_mean_error_deg = s / m.phase_points;
    m.phase_rms_error_deg = std::sqrt(s2 / m.phase_points);
    m.phase_max_error_deg = big;
  }
  return m;
}

}  // namespace seakeep::compare
