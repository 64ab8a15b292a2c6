#include "seakeep/waves/realisation.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::waves {

using core::kPi;

double unit_uniform(std::uint64_t word) { return static_cast<double>(word >> 11) * 0x1.0p-53; }

void RealisationOptions::validate() const {
  const char* where = "realisation";
  core::check::non_negative(omega_min, "omega_min", where);
  core::check::non_negative(omega_max, "omega_max", where);
  if (omega_max > 0.0 && !(omega_max > omega_min)) throw core::InputError(where, "omega_max", "must exceed omega_min");
  core::check::in_range(energy_cut, 0.0, 0.1, "energy_cut", where);
  core::check::positive_count(directions, 1, "directions", where);
  if (rule == FrequencyRule::FftGrid) {
    core::check::positive(dt, "dt", where);
    if (fft_size < 4) throw core::InputError(where, "fft_size", "must be at least 4 for the FFT grid rule");
  } else {
    core::check::positive_count(components, 1, "components", where);
  }
}

namespace {
// Cumulative m0 and m1 of S on a fine uniform grid, for the automatic range and equal-area bands.
struct Cumulative {
  std::vector<double> w, e0, e1;
  double at(const std::vector<double>& e, double x) const {
    if (x <= w.front()) return e.front();
    if (x >= w.back()) return e.back();
    const double h = w[1] - w[0];
    const std::size_t i = std::min(static_cast<std::size_t>((x - w.front()) / h), w.size() - 2);
    const double t = (x - w[i]) / h;
    return e[i] + t * (e[i + 1] - e[i]);
  }
  double inverse(double target) const {  // omega where e0 = target
    auto it = std::lower_bound(e0.begin(), e0.end(), target);
    if (it == e0.begin()) return w.front();
    if (it == e0.end()) return w.back();
    const std::size_t i = static_cast<std::size_t>(it - e0.begin());
    const double span = e0[i] - e0[i - 1];
    const double t = span > 0.0 ? (target - e0[i - 1]) / span : 0.0;
    return w[i - 1] + t * (w[i] - w[i - 1]);
  }
};

Cumulative tabulate(const WaveSpectrum& s) {
  const auto bp = s.breakpoints();
  const double hi = 40.0 * *std::max_element(bp.begin(), bp.end());
  const int n = 80000;
  Cumulative c;
  c.w.resize(n + 1);
  c.e0.assign(n + 1, 0.0);
  c.e1.assign(n + 1, 0.0);
  const double h = hi / n;
  double prev = 0.0;
  for (int i = 0; i <= n; ++i) {
    c.w[i] = i * h;
    const double v = s.density(c.w[i]);
    if (i > 0) {
      c.e0[i] = c.e0[i - 1] + 0.5 * h * (prev + v);
      c.e1[i] = c.e1[i - 1] + 0.5 * h * (c.w[i - 1] * prev + c.w[i] * v);
    }
    prev = v;
  }
  return c;
}
}  // namespace

SeaRealisation random_phase_sea(const WaveSpectrum& s, const RealisationOptions& o) {
  o.validate();
  const Cumulative cum = tabulate(s);
  const double total = cum.e0.back();
  const double lo = o.omega_min > 0.0 ? o.omega_min : cum.inverse(o.energy_cut * total);
  const double hi = o.omega_max > 0.0 ? o.omega_max : cum.inverse((1.0 - o.energy_cut) * total);
  std::vector<DirectionBin> bins{{0.0, 1.0}};
  if (o.spreading != nullptr) bins = discretise(*o.spreading, o.directions);

  std::mt19937_64 rng(o.seed);
  auto draw = [&] { return unit_uniform(rng()); };
  SeaRealisation r;
  std::vector<double> freqs;
  for (const auto& bin : bins) {
    const double heading = o.mean_heading + bin.theta;
    auto add = [&](double w, double a) {
      WaveComponent c;
      c.omega = w;
      c.amplitude = a;
      c.phase = 2.0 * kPi * draw();
      c.heading = heading;
      c.wavenumber = core::wavenumber(w, o.depth);
      r.components.push_back(c);
    };
    switch (o.rule) {
      case FrequencyRule::EqualArea: {
        const double e_lo = cum.at(cum.e0, lo), e_hi = cum.at(cum.e0, hi);
        const double band = (e_hi - e_lo) / o.components;
        double left = lo;
        for (int n = 0; n < o.components; ++n) {
          const double right = n + 1 == o.components ? hi : cum.inverse(e_lo + (n + 1) * band);
          const double m0 = cum.at(cum.e0, right) - cum.at(cum.e0, left);
          const double m1 = cum.at(cum.e1, right) - cum.at(cum.e1, left);
          const double w = m0 > 0.0 ? m1 / m0 : 0.5 * (left + right);
          add(w, std::sqrt(2.0 * band * bin.weight));
          left = right;
        }
        break;
      }
      case FrequencyRule::Randomised: {
        const double dw = (hi - lo) / o.components;
        for (int n = 0; n < o.components; ++n) {
          const double w = lo + (n + draw()) * dw;
          add(w, std::sqrt(2.0 * s.density(w) * dw * bin.weight));
        }
        break;
      }
      case FrequencyRule::FftGrid: {
        const double dw = 2.0 * kPi / (static_cast<double>(o.fft_size) * o.dt);
        const auto j_lo = std::max<long>(1, static_cast<long>(std::ceil(lo / dw)));
        const auto j_hi = std::min<long>(static_cast<long>(o.fft_size / 2) - 1, static_cast<long>(std::floor(hi / dw)));
        if (j_hi < j_lo)
          throw core::InputError("realisation", "fft_size", "the FFT grid has no frequency inside the spectrum's range (dt too large or record too short)");
        for (long j = j_lo; j <= j_hi; ++j) {
          const double w = static_cast<double>(j) * dw;
          add(w, std::sqrt(2.0 * s.density(w) * dw * bin.weight));
        }
        r.repeat_period = static_cast<double>(o.fft_size) * o.dt;
        break;
      }
    }
  }
  for (const auto& c : r.components) freqs.push_back(c.omega);
  std::sort(freqs.begin(), freqs.end());
  r.min_spacing = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < freqs.size(); ++i)
    if (freqs[i] > freqs[i - 1]) r.min_spacing = std::min(r.min_spacing, freqs[i] - freqs[i - 1]);
  return r;
}

}  // namespace seakeep::waves
