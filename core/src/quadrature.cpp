#include "seakeep/core/quadrature.hpp"

#include <cmath>

#include "seakeep/core/error.hpp"

namespace seakeep::core {

namespace {
// integral over [a, b] of the quadratic through (t0, f0), (t1, f1), (t2, f2): two-point Gauss
// evaluation of the Lagrange interpolant, exact for quadratics.
double quadratic_piece(double t0, double t1, double t2, double f0, double f1, double f2, double a, double b) {
  auto q = [&](double t) {
    return f0 * (t - t1) * (t - t2) / ((t0 - t1) * (t0 - t2)) + f1 * (t - t0) * (t - t2) / ((t1 - t0) * (t1 - t2)) +
           f2 * (t - t0) * (t - t1) / ((t2 - t0) * (t2 - t1));
  };
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a), g = half / std::sqrt(3.0);
  return half * (q(mid - g) + q(mid + g));
}
}  // namespace

double integrate_samples(const std::vector<double>& x, const std::vector<double>& f) {
  if (x.size() != f.size() || x.size() < 2) throw NumericalError("integrate_samples: need >= 2 matching samples");
  const std::size_t n = x.size() - 1;  // intervals
  if (n == 1) return 0.5 * (x[1] - x[0]) * (f[0] + f[1]);
  double sum = 0.0;
  const std::size_t paired = n % 2 == 0 ? n : n - 1;
  for (std::size_t i = 0; i < paired; i += 2)
    sum += quadratic_piece(x[i], x[i + 1], x[i + 2], f[i], f[i + 1], f[i + 2], x[i], x[i + 2]);
  if (paired < n) sum += quadratic_piece(x[n - 2], x[n - 1], x[n], f[n - 2], f[n - 1], f[n], x[n - 1], x[n]);
  return sum;
}

}  // namespace seakeep::core
