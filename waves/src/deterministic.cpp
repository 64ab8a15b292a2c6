#include "seakeep/waves/deterministic.hpp"

#include <cmath>
#include <unsupported/Eigen/FFT>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::waves {

using core::kPi;
using Complex = std::complex<double>;

std::vector<Harmonic> decompose_record(const std::vector<double>& samples, double t0, double dt) {
  core::check::positive(dt, "dt", "wave record");
  if (samples.size() < 2) throw core::InputError("wave record", "samples", "needs at least 2 samples");
  for (double v : samples) core::check::finite(v, "elevation", "wave record");
  const std::size_t m = samples.size();
  std::vector<Complex> in(samples.begin(), samples.end()), out;
  Eigen::FFT<double> fft;
  fft.fwd(out, in);  // X_j = sum_m x_m exp(-2 pi i j m / M)
  const double dw = 2.0 * kPi / (static_cast<double>(m) * dt);
  std::vector<Harmonic> h;
  for (std::size_t j = 0; j <= m / 2; ++j) {
    const bool single = j == 0 || (m % 2 == 0 && j == m / 2);
    const double w = static_cast<double>(j) * dw;
    const Complex c = out[j] * ((single ? 1.0 : 2.0) / static_cast<double>(m)) * std::polar(1.0, -w * t0);
    h.push_back({w, c});
  }
  return h;
}

std::vector<double> deterministic_response(const std::vector<double>& samples, double t0, double dt,
                                           const TransferFunction& h, double mu) {
  h.validate();
  auto harmonics = decompose_record(samples, t0, dt);
  for (auto& x : harmonics) x.amplitude *= h(x.omega, mu);
  return synthesise_fft(harmonics, t0, dt, samples.size(), samples.size());
}

SolitaryWave::SolitaryWave(double height, double depth, double g) : h_(height), d_(depth), alpha_(0), c_(0) {
  core::check::positive(height, "height", "solitary wave");
  core::check::positive(depth, "depth", "solitary wave");
  core::check::positive(g, "g", "solitary wave");
  if (height / depth > 0.78)
    throw core::InputError("solitary wave", "height", "h/d = " + core::check::number(height / depth) +
                                                          " exceeds the breaking limit 0.78 (seed 000, 4.3)");
  alpha_ = std::sqrt(3.0 * h_ / (4.0 * d_ * d_ * d_));
  c_ = std::sqrt(g * d_) * (1.0 + h_ / (2.0 * d_));
}

double SolitaryWave::elevation(double x, double t) const {
  const double s = 1.0 / std::cosh(alpha_ * (x - c_ * t));
  return h_ * s * s;
}

std::vector<double> SolitaryWave::record(double x, double t0, double dt, std::size_t count) const {
  std::vector<double> r(count);
  for (std::size_t j = 0; j < count; ++j) r[j] = elevation(x, t0 + static_cast<double>(j) * dt);
  return r;
}

double shoaling_coefficient(double omega, double depth, double g) {
  core::check::positive(omega, "omega", "shoaling");
  core::check::positive(depth, "depth", "shoaling");
  const double kh = core::wavenumber(omega, depth, g) * depth;
  const double factor = kh > 350.0 ? 1.0 : 1.0 + 2.0 * kh / std::sinh(2.0 * kh);
  return 1.0 / std::sqrt(std::tanh(kh) * factor);
}

}  // namespace seakeep::waves
