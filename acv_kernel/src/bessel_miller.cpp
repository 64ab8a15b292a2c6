#include "seakeep/acv_kernel/bessel_miller.hpp"

#include <algorithm>
#include <cmath>

namespace seakeep::acv_kernel {

int bessel_order_limit(double x) {
  return static_cast<int>(std::ceil(x + 15.0 * std::cbrt(x) + 30.0));
}

void bessel_j_orders(double x, int n_max, std::vector<double>& out) {
  out.assign(static_cast<std::size_t>(n_max) + 1, 0.0);
  if (x == 0.0) {
    out[0] = 1.0;
    return;
  }
  if (x < 1e-6) {
    // Two terms of the power series (A&S 9.1.10): J_n = (x/2)^n / n! [1 - (x/2)^2 / (n+1)].
    const double h = 0.5 * x;
    double term = 1.0;
    for (int n = 0; n <= n_max && term > 0.0; ++n) {
      out[static_cast<std::size_t>(n)] = term * (1.0 - h * h / (n + 1.0));
      term *= h / (n + 1.0);
    }
    return;
  }
  // Start (even order) beyond the turning point by ~20 x^{1/3} + 40: there J_start/J_{n<=x} is
  // far below 1e-20, so the backward recurrence has forgotten its arbitrary start.
  int start = std::max(n_max + 20, static_cast<int>(std::ceil(x + 20.0 * std::cbrt(x) + 40.0)));
  if (start % 2 != 0) ++start;
  constexpr double kBig = 1e250;
  constexpr double kScale = 1e-250;
  double j_next = 0.0;      // J_{n+1}
  double j_cur = 1e-300;    // J_n, arbitrary start
  double norm = 0.0;        // J_0 + 2 sum J_2m, accumulated with the same scaling
  const double two_over_x = 2.0 / x;
  for (int n = start; n >= 1; --n) {
    if (n <= n_max) out[static_cast<std::size_t>(n)] = j_cur;
    if (n % 2 == 0) norm += 2.0 * j_cur;
    // J_{n-1} = (2n/x) J_n - J_{n+1}  (A&S 9.1.27)
    const double j_prev = n * two_over_x * j_cur - j_next;
    j_next = j_cur;
    j_cur = j_prev;
    if (std::abs(j_cur) > kBig) {
      j_cur *= kScale;
      j_next *= kScale;
      norm *= kScale;
      const int hi = std::min(n_max, start);
      for (int m = n; m <= hi; ++m) out[static_cast<std::size_t>(m)] *= kScale;
    }
  }
  out[0] = j_cur;
  norm += j_cur;
  const double inv = 1.0 / norm;
  for (double& v : out) v *= inv;
}

}  // namespace seakeep::acv_kernel
