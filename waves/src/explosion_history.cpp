// The exact Cauchy-Poisson field of the explosion crater at one range, for a whole record at once
// (explosion.hpp, exact_elevation_history; docs/theory/waves.md "Exact field at one range").
#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/core/validate.hpp"
#include "seakeep/waves/explosion.hpp"

namespace seakeep::waves {

namespace {

using core::kPi;

// The distance from the nearer crater rim, bounded below: the rim's step in the initial crater
// radiates every wavenumber, and the bound low-passes it within 0.1 R0 of the rim.
double travel_distance(const Crater& c, double r) { return std::max(std::abs(r - c.radius), 0.1 * c.radius); }

// The wavenumber whose group velocity is v (c_g falls monotonically with k for gravity waves);
// 0 when v is at or above the fastest wave sqrt(g d).
double wavenumber_of_group_velocity(double v, double depth, double g) {
  if (!std::isfinite(depth)) return g / (4.0 * v * v);
  if (v >= std::sqrt(g * depth)) return 0.0;
  double lo = 1e-12 / depth, hi = g / (4.0 * v * v) + 10.0 / depth;  // c_g(hi) < v: deep c_g bounds
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    (core::group_velocity(mid, depth, g) > v ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// C-infinity step from 1 at x <= 0 to 0 at x >= 1 (the Planck taper).
double taper(double x) {
  if (x <= 0.0) return 1.0;
  if (x >= 1.0) return 0.0;
  return 1.0 / (1.0 + std::exp(1.0 / (1.0 - x) - 1.0 / x));
}

}  // namespace

double history_cutoff_omega(const Crater& c, double r, double duration, double depth, double g) {
  core::check::positive(c.radius, "crater radius");
  core::check::positive(r, "r");
  core::check::positive(duration, "duration");
  // The waves met at r by `duration` have c_g >= travel distance / duration; kR0 >= 10 keeps the
  // crater's first two spectral lobes (J3 zeros at kR0 = 6.38, 9.76) for short records.
  const double k = std::max(wavenumber_of_group_velocity(travel_distance(c, r) / duration, depth, g), 10.0 / c.radius);
  // Kept whole to 1.5 times that frequency, tapered to 0 at 3 times.
  return 3.0 * core::omega_from_wavenumber(k, depth, g);
}

std::vector<double> exact_elevation_history(const Crater& c, double r, double dt, std::size_t count, double depth,
                                            double g) {
  core::check::positive(c.radius, "crater radius");
  core::check::finite(c.height, "crater height");
  core::check::positive(r, "r");
  core::check::positive(dt, "dt");
  if (count == 0) return {};
  if (count > (std::size_t{1} << 22)) throw core::InputError("explosion history", "count", "more than 2^22 samples");
  const double duration = std::max(1.0, static_cast<double>(count - 1)) * dt;
  const double cutoff = history_cutoff_omega(c, r, duration, depth, g);
  if (cutoff > 0.9 * kPi / dt)
    throw core::InputError("explosion history", "dt",
                           "step " + core::check::number(dt) + " s is too coarse for the waves met at r = " +
                               core::check::number(r) + " m (up to " + core::check::number(cutoff) +
                               " rad/s): use dt <= " + core::check::number(0.9 * kPi / cutoff) + " s");
  // Period P of the omega grid. The kept frequencies have all passed r once the slowest of them,
  // from the far rim, has: t_far = (r + R0) / c_g(cut-off). The copies of the even record at
  // +-t + n P (Poisson summation) stay clear of [0, T] when P >= T + 1.25 t_far.
  const double k_cut = core::wavenumber(cutoff, depth, g);
  const double t_far = (r + c.radius) / core::group_velocity(k_cut, depth, g);
  const double period = std::max(6.0 * duration, duration + 1.25 * t_far);
  std::size_t n = 64;
  while (static_cast<double>(n) * dt < period) n *= 2;
  if (n > (std::size_t{1} << 24))
    throw core::InputError("explosion history", "count", "the record needs an FFT above 2^24 points (r too near the crater)");
  const double domega = 2.0 * kPi / (static_cast<double>(n) * dt);
  // One FFT object (its twiddles cached per size) and buffers per thread: a table calls this once
  // per range.
  thread_local Eigen::FFT<double> fft;
  thread_local std::vector<std::complex<double>> spectrum;
  thread_local std::vector<double> field;
  spectrum.assign(n / 2 + 1, 0.0);
  // glibc's j0 and jn (POSIX) rather than Boost's cyl_bessel_j: 8 and 6 times faster here, and equal
  // to 3e-16 on [0, 200] (measured; Boost stays in exact_elevation, the reference).
  // The range-independent factor J3(k R0) / c_g and k on the omega grid, kept per thread for the
  // last crater, depth and grid step: the ranges of a table mostly share their grid.
  struct Grid {
    double radius = 0.0, depth = 0.0, g = 0.0, domega = 0.0;
    std::vector<double> k, source;
  };
  thread_local Grid grid;
  if (grid.radius != c.radius || !(grid.depth == depth) || grid.g != g || grid.domega != domega) {
    grid = {c.radius, depth, g, domega, {0.0}, {0.0}};
  }
  for (std::size_t j = grid.k.size(); j < n / 2 && static_cast<double>(j) * domega < cutoff; ++j) {
    const double k = core::wavenumber(static_cast<double>(j) * domega, depth, g);
    grid.k.push_back(k);
    grid.source.push_back(::jn(3, k * c.radius) / core::group_velocity(k, depth, g));
  }
  for (std::size_t j = 1; j < n / 2; ++j) {
    const double omega = static_cast<double>(j) * domega;
    if (omega >= cutoff) break;
    const double w = taper((omega - 0.5 * cutoff) / (0.5 * cutoff));
    spectrum[j] = w * grid.source[j] * ::j0(grid.k[j] * r) * domega;
  }
  // The real inverse of the half spectrum (X_0 = X_{n/2} = 0) is 2 Re sum_j X_j exp(+2 pi i j m / n):
  // twice the cosine sum at t_m = m dt.
  fft.SetFlag(Eigen::FFT<double>::Unscaled);
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  fft.inv(field, spectrum, static_cast<Eigen::Index>(n));
  std::vector<double> out(count);
  for (std::size_t m = 0; m < count; ++m) out[m] = -0.5 * c.height * c.radius * field[m];
  return out;
}

}  // namespace seakeep::waves
