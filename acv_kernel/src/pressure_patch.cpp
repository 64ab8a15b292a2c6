#include "seakeep/acv_kernel/pressure_patch.hpp"

#include <cmath>

namespace seakeep::acv_kernel {

double pressure_patch(const KernelParams& p, double x, double y) {
  const double a = p.alpha;
  return 0.25 * (std::tanh(a * (x + 1.0)) - std::tanh(a * (x - 1.0))) *
         (std::tanh(a * (y + p.beta)) - std::tanh(a * (y - p.beta)));
}

double patch_factor(double alpha_prime, double k, double c) {
  const double z = alpha_prime * std::abs(k);
  if (z < 1e-6) {
    // sin(kc)/sinh(a'k) = c/a' (1 - k^2 c^2/6 - z^2/6 + ...)
    return 2.0 * c * (1.0 - (k * k * c * c + z * z) / 6.0);
  }
  // 1/sinh z = 2 e^{-z} / (1 - e^{-2z}), no overflow for large z.
  const double e = std::exp(-z);
  const double inv_sinh = 2.0 * e / (1.0 - e * e);
  return 2.0 * alpha_prime * std::sin(std::abs(k) * c) * inv_sinh;
}

double pressure_patch_ft(const KernelParams& p, double kx, double ky) {
  const double ap = p.alpha_prime();
  return patch_factor(ap, kx, 1.0) * patch_factor(ap, ky, p.beta);
}

double gamma_of_k(double k, double depth) {
  if (depth == kDeepWater) return std::sqrt(k);
  return std::sqrt(k * std::tanh(k * depth));
}

double dgamma_dk(double k, double depth) {
  if (depth == kDeepWater) return k > 0.0 ? 0.5 / std::sqrt(k) : INFINITY;
  const double kh = k * depth;
  if (kh < 1e-4) return std::sqrt(depth) * (1.0 - 0.5 * kh * kh);  // sqrt(h)(1 - (kh)^2/2 + ...)
  const double th = std::tanh(kh);
  const double sech2 = 1.0 - th * th;
  return (th + kh * sech2) / (2.0 * std::sqrt(k * th));
}

}  // namespace seakeep::acv_kernel
