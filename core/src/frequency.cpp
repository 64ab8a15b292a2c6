#include "seakeep/core/frequency.hpp"

#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::core {

namespace {
bool is_deep(double depth) { return std::isinf(depth); }

// Solve x tanh x = y for x >= 0 (x = k h, y = omega^2 h / g). Start from Eckart's (1952)
// approximation x0 = y / sqrt(tanh y), accurate to 5 %, then Newton; f(x) = x tanh x - y is convex
// and increasing for x > 0, so Newton from any point right of the root converges monotonically.
double solve_x_tanh_x(double y) {
  if (y == 0.0) return 0.0;
  double x = y / std::sqrt(std::tanh(y));
  if (x < y) x = y;  // start right of the root (x tanh x < x): monotone Newton
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    const double df = t + x * (1.0 - t * t);
    const double step = f / df;
    x -= step;
    if (std::abs(step) <= 1e-15 * x) return x;
  }
  throw NumericalError("dispersion relation: Newton iteration did not converge for omega^2 h/g = " +
                       check::number(y));
}
}  // namespace

double wavenumber(double omega, double depth, double g) {
  check::non_negative(omega, "omega");
  check::positive(g, "g");
  if (!is_deep(depth)) check::positive(depth, "depth");
  if (is_deep(depth)) return omega * omega / g;
  return solve_x_tanh_x(omega * omega * depth / g) / depth;
}

double omega_from_wavenumber(double k, double depth, double g) {
  check::non_negative(k, "wavenumber");
  check::positive(g, "g");
  if (is_deep(depth)) return std::sqrt(g * k);
  check::positive(depth, "depth");
  return std::sqrt(g * k * std::tanh(k * depth));
}

double group_velocity(double k, double depth, double g) {
  check::positive(k, "wavenumber");
  const double omega = omega_from_wavenumber(k, depth, g);
  if (is_deep(depth) || k * depth > 350.0) return 0.5 * omega / k;
  const double two_kh = 2.0 * k * depth;
  return 0.5 * omega / k * (1.0 + two_kh / std::sinh(two_kh));
}

double encounter_frequency(double omega, double k, double speed, double heading) {
  return omega - k * speed * std::cos(heading);
}

WaveFrequency WaveFrequency::from_omega(double omega, double depth, double g) {
  check::positive(omega, "omega");
  const double k = core::wavenumber(omega, depth, g);
  return {omega, 2.0 * kPi / omega, k, 2.0 * kPi / k, depth};
}

WaveFrequency WaveFrequency::from_period(double period, double depth, double g) {
  check::positive(period, "period");
  return from_omega(2.0 * kPi / period, depth, g);
}

WaveFrequency WaveFrequency::from_wavenumber(double k, double depth, double g) {
  check::positive(k, "wavenumber");
  const double omega = omega_from_wavenumber(k, depth, g);
  return {omega, 2.0 * kPi / omega, k, 2.0 * kPi / k, depth};
}

WaveFrequency WaveFrequency::from_wavelength(double wavelength, double depth, double g) {
  check::positive(wavelength, "wavelength");
  return from_wavenumber(2.0 * kPi / wavelength, depth, g);
}

}  // namespace seakeep::core
