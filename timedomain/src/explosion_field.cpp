// The explosion's exact Cauchy-Poisson field tabulated on the ranges the craft's nominal track sweeps
// (wave_field.hpp, ExplosionField).
#include <algorithm>
#include <cmath>
#include <limits>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/core/parallel.hpp"
#include "seakeep/timedomain/wave_field.hpp"

namespace seakeep::timedomain {

namespace {

// Catmull-Rom weights for the four nodes around a fractional position u in [0, 1).
void catmull_rom(double u, double w[4]) {
  const double u2 = u * u, u3 = u2 * u;
  w[0] = 0.5 * (-u3 + 2.0 * u2 - u);
  w[1] = 0.5 * (3.0 * u3 - 5.0 * u2 + 2.0);
  w[2] = 0.5 * (-3.0 * u3 + 4.0 * u2 + u);
  w[3] = 0.5 * (u3 - u2);
}

// Their derivatives d/du.
void catmull_rom_slope(double u, double w[4]) {
  const double u2 = u * u;
  w[0] = 0.5 * (-3.0 * u2 + 4.0 * u - 1.0);
  w[1] = 0.5 * (9.0 * u2 - 10.0 * u);
  w[2] = 0.5 * (-9.0 * u2 + 8.0 * u + 1.0);
  w[3] = 0.5 * (3.0 * u2 - 2.0 * u);
}

double track_range(const ExplosionTrack& k, double t) { return std::hypot(k.speed * t - k.burst_x, -k.burst_y); }

// C1 cubic Hermite on [x1, x2] through p1, p2 with Catmull-Rom tangents from the neighbours: the
// value and the slope d/dx at `at`.
struct Hermite {
  double value, slope;
};
Hermite hermite(const double x[4], const double p[4], double at) {
  const double h = x[2] - x[1], u = (at - x[1]) / h, u2 = u * u, u3 = u2 * u;
  const double m1 = (p[2] - p[0]) / (x[2] - x[0]) * h, m2 = (p[3] - p[1]) / (x[3] - x[1]) * h;
  const double value = (2.0 * u3 - 3.0 * u2 + 1.0) * p[1] + (u3 - 2.0 * u2 + u) * m1 + (-2.0 * u3 + 3.0 * u2) * p[2] +
                       (u3 - u2) * m2;
  const double slope = (6.0 * u2 - 6.0 * u) * p[1] + (3.0 * u2 - 4.0 * u + 1.0) * m1 + (-6.0 * u2 + 6.0 * u) * p[2] +
                       (3.0 * u2 - 2.0 * u) * m2;
  return {value, slope / h};
}

}  // namespace

ExplosionField::ExplosionField(const ExplosionTrack& track) : k_(track) {
  if (!(k_.start >= 0.0) || !(k_.duration >= k_.start) || !(k_.half_width > 0.0) || !(k_.steps_per_wave >= 8.0) || !(k_.max_dt > 0.0) ||
      !(k_.max_dr > 0.0) || !(k_.speed >= 0.0))
    throw core::InputError("explosion wave", "table",
                           "needs 0 <= start <= duration, a positive width, 8 or more steps per wave and positive step caps");
  // The nominal track, sampled finely enough that the craft moves less than a quarter of its reach.
  const double ds = std::min(1.0, 0.25 * k_.half_width / std::max(k_.speed, 1e-9));
  const std::size_t samples = static_cast<std::size_t>(std::ceil((k_.duration - k_.start) / ds)) + 2;
  if (samples > 10000000) throw core::InputError("explosion wave", "duration", "the track needs more than 1e7 samples");
  std::vector<double> along(samples);
  for (std::size_t n = 0; n < samples; ++n) along[n] = track_range(k_, std::min(k_.start + static_cast<double>(n) * ds, k_.duration));
  const double reach = k_.half_width + 2.0 * k_.max_dr;
  const auto [lo_it, hi_it] = std::minmax_element(along.begin(), along.end());
  const double lo = *lo_it - reach, hi = *hi_it + reach;
  // The last time the track is within reach of range r (-1: never).
  auto last_time = [&](double r) {
    for (std::size_t n = samples; n-- > 0;)
      if (std::abs(along[n] - r) <= reach + k_.speed * ds) return std::min(k_.start + static_cast<double>(n + 1) * ds, k_.duration);
    return -1.0;
  };
  // Steps at range r: steps_per_wave per period and wavelength of the shortest waves met there.
  struct Steps {
    double dt, dr, t_last;
  };
  auto steps = [&](double r) -> Steps {
    const double t_last = last_time(r);
    if (t_last <= 0.0) return {k_.max_dt, k_.max_dr, -1.0};
    const double omega = waves::history_cutoff_omega(k_.crater, r, std::max(t_last, 1.0), k_.depth, k_.g) / 3.0;
    const double k = core::wavenumber(omega, k_.depth, k_.g);
    // The step max_dt / 2^m: neighbouring ranges mostly share it, and with it the stencil weights.
    const double dt = 2.0 * core::kPi / (k_.steps_per_wave * omega);
    return {dt >= k_.max_dt ? k_.max_dt : k_.max_dt * std::exp2(-std::ceil(std::log2(k_.max_dt / dt))),
            std::clamp(2.0 * core::kPi / (k_.steps_per_wave * k), 1e-3 * k_.crater.radius, k_.max_dr), t_last};
  };
  // Ranges from one step below lo to two above hi (the stencils' neighbours).
  std::vector<double> t_last;
  double r = std::max(lo - k_.max_dr, 1e-3 * k_.crater.radius);
  while (true) {
    const Steps a = steps(r);
    r_.push_back(r);
    dt_.push_back(a.dt);
    t_last.push_back(a.t_last);
    if (r > hi + 2.0 * k_.max_dr) break;
    if (r_.size() > 1000000) throw core::InputError("explosion wave", "table", "more than 1e6 ranges");
    r += std::min(a.dr, steps(r + a.dr).dr);
  }
  length_.assign(r_.size(), 0);
  first_.assign(r_.size(), 0);
  std::size_t total = 0;
  for (std::size_t j = 0; j < r_.size(); ++j) {
    if (t_last[j] > 0.0) length_[j] = static_cast<std::size_t>(std::ceil(t_last[j] / dt_[j])) + 3;
    first_[j] = total;
    total += length_[j];
  }
  if (total > 200000000) throw core::InputError("explosion wave", "table", "more than 2e8 values");
  eta_.assign(total, 0.0);
  core::parallel_for(r_.size(), k_.threads, [&](std::size_t j, int) {
    if (length_[j] == 0) return;
    const std::vector<double> h = waves::exact_elevation_history(k_.crater, r_[j], dt_[j], length_[j], k_.depth, k_.g);
    std::copy(h.begin(), h.end(), eta_.begin() + static_cast<std::ptrdiff_t>(first_[j]));
  });
}

void ExplosionField::stencil(std::size_t j, long jt, const double w[4], const double dw[4], double& value,
                             double& rate) const {
  const double* e = eta_.data() + first_[j];
  // Row -1 is row 1: the Cauchy-Poisson record of a crater released from rest is even in t.
  value = rate = 0.0;
  for (int a = 0; a < 4; ++a) {
    const double v = e[std::abs(jt - 1 + a)];
    value += w[a] * v;
    rate += dw[a] * v;
  }
  rate /= dt_[j];
}

// The interpolant and its exact derivatives from one stencil.
WaveSample ExplosionField::at(double x, double y, double t) const {
  if (t <= 0.0) return {};
  const double dx = x - k_.burst_x, dy = y - k_.burst_y, r = std::hypot(dx, dy);
  const auto it = std::upper_bound(r_.begin(), r_.end(), r);
  if (it - r_.begin() < 2 || r_.end() - it < 2) return {};
  const std::size_t j = static_cast<std::size_t>(it - r_.begin()) - 1;  // r_[j] <= r < r_[j + 1]
  double xs[4], p[4], q[4], w[4], dw[4], dt = 0.0;
  long jt = 0;
  for (int b = 0; b < 4; ++b) {
    const std::size_t col = j - 1 + b;
    xs[b] = r_[col];
    if (dt_[col] != dt) {  // the weights of this step (shared by neighbours of the same step)
      dt = dt_[col];
      const double ft = t / dt;
      jt = static_cast<long>(std::floor(ft));
      catmull_rom(ft - static_cast<double>(jt), w);
      catmull_rom_slope(ft - static_cast<double>(jt), dw);
    }
    if (jt + 2 >= static_cast<long>(length_[col])) return {};  // beyond a record: off the nominal track
    stencil(col, jt, w, dw, p[b], q[b]);
  }
  const Hermite e = hermite(xs, p, r), et = hermite(xs, q, r);
  return {e.value, et.value, r > 0.0 ? e.slope * dx / r : 0.0, r > 0.0 ? e.slope * dy / r : 0.0};
}

}  // namespace seakeep::timedomain
