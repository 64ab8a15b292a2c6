#include "seakeep/waves/statistics.hpp"

#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::waves {

using core::kPi;

SpectralMoments moments_from_table(const std::vector<double>& omega, const std::vector<double>& s) {
  if (omega.size() != s.size() || omega.size() < 2)
    throw core::InputError("spectrum table", "omega", "needs at least 2 (omega, S) pairs of equal length");
  SpectralMoments m;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    core::check::non_negative(omega[i], "omega");
    core::check::non_negative(s[i], "S");
    if (i == 0) continue;
    if (!(omega[i] > omega[i - 1])) throw core::InputError("spectrum table", "omega", "must be strictly increasing");
    const double h = 0.5 * (omega[i] - omega[i - 1]);
    const double a = omega[i - 1], b = omega[i];
    m.m0 += h * (s[i - 1] + s[i]);
    m.m1 += h * (a * s[i - 1] + b * s[i]);
    m.m2 += h * (a * a * s[i - 1] + b * b * s[i]);
    m.m4 += h * (a * a * a * a * s[i - 1] + b * b * b * b * s[i]);
  }
  return m;
}

double rms(const SpectralMoments& m) { return std::sqrt(m.m0); }
double significant_amplitude(const SpectralMoments& m) { return 2.0 * std::sqrt(m.m0); }
double significant_height(const SpectralMoments& m) { return 4.0 * std::sqrt(m.m0); }
double zero_crossing_period(const SpectralMoments& m) { return 2.0 * kPi * std::sqrt(m.m0 / m.m2); }
double mean_period(const SpectralMoments& m) { return 2.0 * kPi * m.m0 / m.m1; }
double crest_period(const SpectralMoments& m) { return 2.0 * kPi * std::sqrt(m.m2 / m.m4); }
double bandwidth(const SpectralMoments& m) { return std::sqrt(std::max(0.0, 1.0 - m.m2 * m.m2 / (m.m0 * m.m4))); }

double exceedance_probability(const SpectralMoments& m, double a) {
  core::check::non_negative(a, "amplitude");
  return std::exp(-a * a / (2.0 * m.m0));
}

double most_probable_maximum(const SpectralMoments& m, double duration) {
  core::check::positive(duration, "duration");
  const double n = duration / zero_crossing_period(m);
  if (!(n > 1.0)) throw core::InputError("most_probable_maximum", "duration", "shorter than one mean zero-crossing period");
  return std::sqrt(2.0 * m.m0 * std::log(n));
}

double deck_wetness_probability(const SpectralMoments& m, double freeboard) {
  core::check::non_negative(freeboard, "freeboard");
  core::check::positive(m.m0, "relative motion m0");
  return std::exp(-freeboard * freeboard / (2.0 * m.m0));
}

double slamming_probability(const SpectralMoments& m, double draft, double threshold_velocity) {
  core::check::non_negative(draft, "draft");
  core::check::non_negative(threshold_velocity, "threshold velocity");
  core::check::positive(m.m0, "relative motion m0");
  core::check::positive(m.m2, "relative motion m2");
  return std::exp(-draft * draft / (2.0 * m.m0) - threshold_velocity * threshold_velocity / (2.0 * m.m2));
}

double ochi_threshold_velocity(double length, double g) {
  core::check::positive(length, "length");
  return 0.093 * std::sqrt(g * length);
}

double events_per_hour(const SpectralMoments& m, double probability) {
  core::check::in_range(probability, 0.0, 1.0, "probability");
  return 3600.0 * probability / zero_crossing_period(m);
}

}  // namespace seakeep::waves
