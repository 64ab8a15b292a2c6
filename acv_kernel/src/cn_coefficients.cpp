#include "seakeep/acv_kernel/cn_coefficients.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "seakeep/core/constants.hpp"

namespace seakeep::acv_kernel {
namespace {

// Points on the half-period phi = 4 theta in [0, pi]. v(phi/4) has complex singularities at
// Im(phi) ~ 4 pi / k', so the trapezoid aliasing error ~ exp(-2 L * 4 pi/k') is below 1e-17 for
// L = 192 and k' <= kCnMaxKPrime.
constexpr int kL = 192;

struct CosTable {
  std::array<double, (kL + 1) * (kL + 1)> c{};
  CosTable() {
    for (int j = 0; j <= kL; ++j)
      for (int m = 0; m <= kL; ++m) c[j * (kL + 1) + m] = std::cos(core::kPi * j * m / kL);
  }
};

const CosTable& cos_table() {
  static const CosTable table;
  return table;
}

// 1/sinh z without overflow.
double inv_sinh(double z) {
  if (z < 1e-8) return 1.0 / z;
  const double e = std::exp(-z);
  return 2.0 * e / (1.0 - e * e);
}

}  // namespace

void cn_exact(double k_prime, int j_count, std::vector<double>& c) {
  c.assign(static_cast<std::size_t>(std::max(j_count, 0)), 0.0);
  if (j_count <= 0) return;
  const double kp = std::max(k_prime, 1e-8);
  // g_m = v(theta_m), theta_m = m pi / (4 L), m = 0..L (v is even about pi/4); limit v(0) = 2 / (k' sinh k').
  std::array<double, kL + 1> g{};
  for (int m = 0; m <= kL; ++m) {
    const double theta = core::kPi * m / (4.0 * kL);
    if (m == 0) {
      g[0] = 2.0 * inv_sinh(kp) / kp;
    } else {
      g[m] = std::sin(2.0 * theta) * inv_sinh(kp * std::cos(theta)) * inv_sinh(kp * std::sin(theta));
    }
  }
  // V_j = 2 int_0^{pi/4} v cos(4 j theta) d theta = (1/2) int_0^pi v(phi/4) cos(j phi) d phi,
  // trapezoid (DCT-I). Coefficients decay like exp(-4 pi j / k'); stop once negligible.
  // Aliasing adds V_{2L-j}: negligible for j <= L - 8 when k' <= kCnMaxKPrime.
  const int j_needed = std::min(j_count, kL - 8);
  const auto& tab = cos_table().c;
  const double w = 0.5 * core::kPi / kL;
  double sum_c = 0.0;
  const double c_inf = 0.5 * core::kPi * inv_sinh(kp) / kp;  // (pi/4) v(0)
  int j = 0;
  for (; j < j_needed; ++j) {
    const double* row = &tab[static_cast<std::size_t>(j) * (kL + 1)];
    double s = 0.5 * (g[0] * row[0] + g[kL] * row[kL]);
    for (int m = 1; m < kL; ++m) s += g[m] * row[m];
    const double vj = w * s;
    sum_c += (j == 0) ? 0.5 * vj : vj;
    c[static_cast<std::size_t>(j)] = sum_c;
    if (j > 4 && std::abs(vj) < 1e-18 * c_inf) {
      ++j;
      break;
    }
  }
  for (; j < j_count; ++j) c[static_cast<std::size_t>(j)] = sum_c;
}

double cn_asymptotic(double k_prime, int n) {
  return 0.5 * core::kPi * std::tanh(n * core::kPi / k_prime) / (k_prime * std::sinh(k_prime));
}

}  // namespace seakeep::acv_kernel
