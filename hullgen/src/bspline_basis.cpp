#include "bspline_basis.hpp"

#include <algorithm>
#include <cmath>

namespace seakeep::hullgen::detail {

BsplineBasis::BsplineBasis(int intervals) : intervals_(intervals) {
  for (int k = 0; k < kDegree; ++k) knots_.push_back(0.0);
  for (int k = 0; k <= intervals_; ++k) knots_.push_back(static_cast<double>(k) / intervals_);
  for (int k = 0; k < kDegree; ++k) knots_.push_back(1.0);
}

int BsplineBasis::span(double u) const {
  const double v = std::clamp(u, 0.0, 1.0);
  return std::min(static_cast<int>(std::floor(v * intervals_)), intervals_ - 1);
}

// B_{i,p}(u) or its derivative, spans closed on the right at u = 1 (the last span owns u = 1).
double BsplineBasis::basis(int i, int p, double u, int derivative) const {
  const double ti = knots_[i], ti1 = knots_[i + 1];
  if (derivative > p) return 0.0;
  if (p == 0) {
    if (ti1 <= ti) return 0.0;
    const int s = span(u) + kDegree;  // index of the knot starting u's span
    return i == s ? 1.0 : 0.0;
  }
  const double dl = knots_[i + p] - ti, dr = knots_[i + p + 1] - ti1;
  if (derivative > 0) {  // (d/du) B_{i,p} = p [B_{i,p-1} / dl - B_{i+1,p-1} / dr]
    double d = 0.0;
    if (dl > 0.0) d += p * basis(i, p - 1, u, derivative - 1) / dl;
    if (dr > 0.0) d -= p * basis(i + 1, p - 1, u, derivative - 1) / dr;
    return d;
  }
  double v = 0.0;
  if (dl > 0.0) v += (u - ti) / dl * basis(i, p - 1, u, 0);
  if (dr > 0.0) v += (knots_[i + p + 1] - u) / dr * basis(i + 1, p - 1, u, 0);
  return v;
}

void BsplineBasis::evaluate(double u, int derivative, double out[4]) const {
  const double v = std::clamp(u, 0.0, 1.0);
  const int s = span(v);
  for (int k = 0; k < 4; ++k) out[k] = basis(s + k, kDegree, v, derivative);
}

std::vector<std::vector<double>> BsplineBasis::gram(int derivative) const {
  const int n = size();
  std::vector<std::vector<double>> g(n, std::vector<double>(n, 0.0));
  // Gauss-Legendre 4 points on [-1, 1].
  const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double wa = (18.0 + std::sqrt(30.0)) / 36.0, wb = (18.0 - std::sqrt(30.0)) / 36.0;
  const double nodes[4] = {-b, -a, a, b}, weights[4] = {wb, wa, wa, wb};
  const double h = 1.0 / intervals_;
  for (int s = 0; s < intervals_; ++s)
    for (int q = 0; q < 4; ++q) {
      const double u = (s + 0.5 + 0.5 * nodes[q]) * h, w = 0.5 * h * weights[q];
      double f[4];
      evaluate(u, derivative, f);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) g[s + i][s + j] += w * f[i] * f[j];
    }
  return g;
}

}  // namespace seakeep::hullgen::detail
