#include "seakeep/strip/surge.hpp"

#include <array>
#include <cmath>

#include "seakeep/core/validate.hpp"

namespace seakeep::strip {

double spheroid_surge_coefficient(double l_over_d) {
  core::check::in_range(l_over_d, 1.0, 1e6, "length_over_diameter");
  const double e2 = 1.0 - 1.0 / (l_over_d * l_over_d), e = std::sqrt(e2);
  double alpha0;
  if (e < 0.5) {
    // artanh e - e = e^3 (1/3 + e^2/5 + e^4/7 + ...): the closed form cancels for small e.
    double sum = 0.0, term = 1.0;
    for (int n = 0; n < 60; ++n, term *= e2) sum += term / (2 * n + 3);
    alpha0 = 2.0 * (1.0 - e2) * sum;
  } else {
    alpha0 = 2.0 * (1.0 - e2) / (e2 * e) * (std::atanh(e) - e);
  }
  return alpha0 / (2.0 - alpha0);
}

// Green's theorem on the half section (port half, centreline and waterline closing it): the area
// integral of f = e^{kz} cos(a y), a = k sin mu, equals the line integral of F dz along the hull
// contour, F = e^{kz} sin(a y) / a (F = 0 on the centreline, dz = 0 on the waterline), and z f gives
// z F; 3-point Gauss-Legendre on each offset segment.
SurgePressure surge_pressure(const std::vector<Point>& offsets, double k, double sin_mu) {
  static constexpr std::array<double, 3> t{-0.7745966692414834, 0.0, 0.7745966692414834};
  static constexpr std::array<double, 3> w{5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double a = k * sin_mu;
  double half = 0.0, half_z = 0.0;
  for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
    const Point p0 = offsets[i], p1 = offsets[i + 1];
    const double dz = p1.imag() - p0.imag();
    if (dz == 0.0) continue;
    double sum = 0.0, sum_z = 0.0;
    for (int g = 0; g < 3; ++g) {
      const Point p = 0.5 * (p0 + p1) + 0.5 * t[g] * (p1 - p0);
      const double y = p.real(), ay = a * y;
      const double sinc = std::abs(ay) < 1e-4 ? 1.0 - ay * ay / 6.0 : std::sin(ay) / ay;
      const double f = w[g] * std::exp(k * p.imag()) * y * sinc;
      sum += f;
      sum_z += f * p.imag();
    }
    half += 0.5 * dz * sum;
    half_z += 0.5 * dz * sum_z;
  }
  return {2.0 * half, 2.0 * half_z};
}

}  // namespace seakeep::strip
