#include "seakeep/acv_kernel/steady_motion.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <functional>

#include "seakeep/acv_kernel/pressure_patch.hpp"
#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"

namespace seakeep::acv_kernel {

namespace {

using Gauss = boost::math::quadrature::gauss<double, 20>;

// Gauss-Legendre on [a, b] in panels no wider than h_max.
double integrate(const std::function<double(double)>& f, double a, double b, double h_max) {
  if (!(b > a)) return 0.0;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / h_max)));
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += Gauss::integrate(f, a + (b - a) * i / n, a + (b - a) * (i + 1) / n);
  return sum;
}

// The same on [0, b] with panels growing geometrically from `first` (a peak of width ~first at 0).
double integrate_graded(const std::function<double(double)>& f, double b, double first, double h_max) {
  double sum = 0.0, lo = 0.0, width = std::min(first, b);
  while (lo < b) {
    const double hi = std::min(b, lo + width);
    sum += Gauss::integrate(f, lo, hi);
    lo = hi;
    width = std::min(2.0 * width, h_max);
  }
  return sum;
}

// Supercritical theta < theta_c: gamma^2 - kx^2 F^2 ~ k^2 (h - F^2 c^2) + O(k^4 h^3) has structure
// on the scale sqrt(1 - F^2 c^2 / h) / h, which the first panels must resolve.
double small_k_scale(const KernelParams& p, double f, double c, double h_max) {
  return std::min(h_max, 0.1 * std::sqrt(std::max(1e-12, 1.0 - f * f * c * c / p.depth)) / p.depth);
}

double gamma2(double k, const KernelParams& p) { return p.deep() ? k : k * std::tanh(k * p.depth); }

void check(const KernelParams& p, double froude_a, double eps, const char* where) {
  p.validate();
  if (!(froude_a > 0.0)) throw core::InputError(where, "froude", "must be > 0");
  if (!(eps >= 0.0)) throw core::InputError(where, "eps", "must be >= 0");
}

// theta in [0, pi/2]. Supercritical (F^2 > h): the k integrand changes character at theta_c =
// arccos(sqrt(h)/F) (k0 ~ sqrt(theta - theta_c) above, a small-k bump of width ~sqrt(h - F^2 c^2)
// below), so each side is integrated with theta = theta_c -+ span v^2.
double integrate_theta(const KernelParams& p, double froude_a, const std::function<double(double)>& g) {
  const double f2 = froude_a * froude_a;
  const int panels = 32;
  if (p.deep() || f2 <= p.depth) return integrate(g, 0.0, 0.5 * core::kPi, 0.5 * core::kPi / panels);
  const double tc = std::acos(std::sqrt(p.depth / f2));
  const double up = 0.5 * core::kPi - tc;
  const double above = integrate([&](double v) { return g(tc + up * v * v) * 2.0 * up * v; }, 0.0, 1.0, 1.0 / panels);
  const double below = integrate([&](double v) { return g(tc - tc * v * v) * 2.0 * tc * v; }, 0.0, 1.0, 1.0 / panels);
  return above + below;
}

}  // namespace

double steady_wavenumber(const KernelParams& p, double froude_a, double c) {
  const double fc2 = froude_a * froude_a * c * c;
  if (p.deep()) return 1.0 / fc2;
  if (fc2 >= p.depth) return 0.0;
  // F^2 c^2 = tanh(kh) / k: the left side is below h = the right side's value at k = 0, and at
  // k = 1 / (F^2 c^2) tanh < 1 puts it above.
  auto g = [&](double k) {
    const double kh = k * p.depth;
    return fc2 - (kh < 1e-6 ? p.depth * (1.0 - kh * kh / 3.0) : std::tanh(kh) / k);
  };
  const double hi = 1.0 / fc2;
  if (g(hi) <= 0.0) return hi;  // tanh(h / (F^2 c^2)) = 1 in double precision
  std::uintmax_t iters = 300;
  const auto r = boost::math::tools::toms748_solve(g, 0.0, hi, boost::math::tools::eps_tolerance<double>(52), iters);
  return 0.5 * (r.first + r.second);
}

double steady_elevation(const KernelParams& p, double froude_a, double x, double y, double eps) {
  check(p, froude_a, eps, "steady_elevation");
  const double f = froude_a, ap = p.alpha_prime();
  const double k_max = 30.0 / ap;  // P-hat ~ exp(-alpha' k (|cos| + |sin|)) <= e^-30
  // 20-point panels over about half a period of cos(kx x) cos(ky y) sin(kx) sin(beta ky)
  const double h_osc = std::min(2.0, 4.0 / (1.0 + std::abs(x) + std::abs(y)));
  auto per_theta = [&](double th) {
    const double c = std::cos(th), s = std::sin(th);
    // k P-hat cos(ky y) Re[G e^{i kx x}]
    auto h = [&](double k) {
      if (k <= 0.0) return 0.0;
      const double kx = k * c, ky = k * s, g2 = gamma2(k, p);
      const double a = g2 - kx * kx * f * f + eps * eps, b = 2.0 * eps * kx * f;
      const double q = g2 / (a * a + b * b);
      return k * pressure_patch_ft(p, kx, ky) * std::cos(ky * y) * q * (a * std::cos(kx * x) - b * std::sin(kx * x));
    };
    const double k0 = steady_wavenumber(p, f, c);
    if (k0 >= 0.5 * k_max) return integrate(h, 0.0, k_max, h_osc);
    if (k0 <= 0.0) return integrate_graded(h, k_max, small_k_scale(p, f, c, h_osc), h_osc);
    // Split symmetrically about the pole: h(k0 - u) + h(k0 + u) is regular at u = 0 for eps = 0
    // (principal value) and a resolved Lorentzian of width ~eps for eps > 0.
    auto pair = [&](double u) { return h(k0 - u) + h(k0 + u); };
    const double first = eps > 0.0 ? std::min(0.05 * eps, 0.01 * k0) : h_osc;
    double v = integrate_graded(pair, k0, first, h_osc) + integrate(h, 2.0 * k0, k_max, h_osc);
    if (eps == 0.0) {
      // Residue: Im G -> pi gamma^2 delta(D), D = gamma^2 - kx^2 F^2, |D'(k0)| = k0 F^2 c^2 (1 - q).
      const double q = p.deep() ? 0.0 : 2.0 * k0 * p.depth / std::sinh(2.0 * k0 * p.depth);
      const double res = core::kPi * k0 * k0 * pressure_patch_ft(p, k0 * c, k0 * s) * std::cos(k0 * s * y) *
                         std::sin(k0 * c * x) / (1.0 - q);
      v -= res;  // -Im G sin(kx x) term
    }
    return v;
  };
  return -integrate_theta(p, f, per_theta) / (core::kPi * core::kPi);
}

double fading_memory_wave_resistance(const KernelParams& p, double froude_a, double eps) {
  check(p, froude_a, eps, "fading_memory_wave_resistance");
  if (eps == 0.0) throw core::InputError("fading_memory_wave_resistance", "eps", "must be > 0 (eps = 0: steady_wave_resistance)");
  const double f = froude_a, ap = p.alpha_prime();
  const double k_max = 15.0 / ap;  // |P-hat|^2 <= e^-30
  auto per_theta = [&](double th) {
    const double c = std::cos(th), s = std::sin(th);
    auto h = [&](double k) {  // k |P-hat|^2 kx Im G
      if (k <= 0.0) return 0.0;
      const double kx = k * c, g2 = gamma2(k, p);
      const double a = g2 - kx * kx * f * f + eps * eps, b = 2.0 * eps * kx * f;
      const double ph = pressure_patch_ft(p, kx, k * s);
      return k * ph * ph * kx * g2 * b / (a * a + b * b);
    };
    const double k0 = steady_wavenumber(p, f, c);
    if (k0 >= 0.5 * k_max) return integrate(h, 0.0, k_max, 2.0);
    if (k0 <= 0.0) return integrate_graded(h, k_max, small_k_scale(p, f, c, 2.0), 2.0);
    auto pair = [&](double u) { return h(k0 - u) + h(k0 + u); };
    return integrate_graded(pair, k0, std::min(0.05 * eps, 0.01 * k0), 2.0) + integrate(h, 2.0 * k0, k_max, 2.0);
  };
  return integrate_theta(p, f, per_theta) / (core::kPi * core::kPi);
}

}  // namespace seakeep::acv_kernel
