// Response statistics: encounter transformation conserves energy, wave-frequency-domain moments
// equal encounter-domain moments and the closed forms of the Ochi-Hubble moments, short-crested
// averaging, Rayleigh statistics, MSI formula values, operability over a scatter diagram.
#include <gtest/gtest.h>

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/quadrature/exp_sinh.hpp>
#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/waves/response_spectrum.hpp"

namespace sw = seakeep::waves;
using seakeep::core::kPi;
constexpr double g = 9.80665;

namespace {
// integral_0^inf f(omega_e) d omega_e split at the following-sea fold 1/(4a) where S_e is singular.
template <class F>
double integrate_encounter(F f, double speed, double mu) {
  const double a = speed * std::cos(mu) / g;
  boost::math::quadrature::tanh_sinh<double> ts;
  boost::math::quadrature::exp_sinh<double> es;
  if (a > 0) {
    const double fold = 1.0 / (4 * a);
    return ts.integrate(f, 0.0, fold, 1e-12) + es.integrate(f, fold, std::numeric_limits<double>::infinity(), 1e-12);
  }
  return es.integrate(f, 0.0, std::numeric_limits<double>::infinity(), 1e-12);
}
}  // namespace

TEST(EncounterSpectrum, ConservesTheSpectralEnergyForEveryHeading) {
  const sw::OchiHubble s({2.0, 0.6, 3.0}, {0.0, 1.0, 1.0});
  const double m0 = s.exact_moment(0);
  for (double mu_deg : {180.0, 135.0, 90.0, 45.0, 0.0}) {
    const double mu = mu_deg * kPi / 180, U = 8.0;
    const double e = integrate_encounter([&](double we) { return sw::encounter_spectrum(s, U, mu, we); }, U, mu);
    EXPECT_NEAR(e / m0, 1.0, 1e-7) << mu_deg;
  }
}

TEST(ResponseMoments, WaveFrequencyDomainEqualsEncounterDomainAndClosedForm) {
  // Ochi-Hubble lambda = 3 has finite m_n for n < 12: m2e = m2 + 2 a m3 + a^2 m4 in head seas
  // (omega_e = omega + a omega^2, a = U/g) from the exact Gamma-function moments.
  const sw::OchiHubble s({2.0, 0.6, 3.0}, {0.0, 1.0, 1.0});
  const double U = 10.0;
  const auto one = sw::constant_transfer_function("zeta", 1.0, 1e-3, 12.0, U);
  sw::SeaState sea;
  sea.spectrum = &s;
  sea.mean_heading = kPi;
  const auto m = sw::response_moments(sea, one, U);
  const double a = U / g;
  const double m2e = s.exact_moment(2) + 2 * a * s.exact_moment(3) + a * a * s.exact_moment(4);
  EXPECT_NEAR(m.m0 / s.exact_moment(0), 1.0, 1e-8);
  EXPECT_NEAR(m.m2 / m2e, 1.0, 1e-8);
  // following seas (fold inside the spectrum): same m2 by the encounter-domain integral
  sea.mean_heading = 0.3;
  const auto mf = sw::response_moments(sea, one, U);
  const double m2_enc = integrate_encounter(
      [&](double we) { return we * we * sw::encounter_spectrum(s, U, 0.3, we); }, U, 0.3);
  EXPECT_NEAR(mf.m2 / m2_enc, 1.0, 1e-6);
  EXPECT_NEAR(mf.m0 / s.exact_moment(0), 1.0, 1e-8);
}

TEST(ResponseMoments, ShortCrestedAveragingOfCosineSquaredResponse) {
  // |H| = |cos mu| with cos^2 spreading about mu0 = 0: m0 = (Hs^2/16) int (2/pi) cos^4 = (3/4) Hs^2/16.
  sw::TransferFunction h;
  h.name = "sway-like";
  h.omega = {0.01, 10.0};
  for (int i = 0; i <= 720; ++i) h.heading.push_back(-kPi + 2 * kPi * i / 720.0);
  h.heading.back() = kPi - 1e-12;
  h.heading.pop_back();
  for (double mu : h.heading) for (int k = 0; k < 2; ++k) h.values.push_back(std::abs(std::cos(mu)));
  const sw::PiersonMoskowitz s(2.0, 8.0);
  const sw::CosPowerSpreading d(2.0);
  sw::SeaState sea;
  sea.spectrum = &s;
  sea.spreading = &d;
  sea.directions = 181;
  const double m0 = sw::spectral_moment(s, 0, 0.01, 10.0);
  EXPECT_NEAR(sw::response_moments(sea, h, 0.0).m0 / (0.75 * m0), 1.0, 2e-4);
  sea.spreading = nullptr;
  EXPECT_NEAR(sw::response_moments(sea, h, 0.0).m0 / m0, 1.0, 1e-8);
}

TEST(ResponseMoments, RefusesATableForAnotherSpeed) {
  const sw::PiersonMoskowitz s(2.0, 8.0);
  const auto one = sw::constant_transfer_function("zeta", 1.0, 0.1, 3.0, 5.0);
  sw::SeaState sea;
  sea.spectrum = &s;
  EXPECT_THROW(sw::response_moments(sea, one, 0.0), seakeep::core::InputError);
}

TEST(Statistics, RayleighRelationsAndTabulatedMoments) {
  const sw::PiersonMoskowitz s(4.0, 10.0);
  std::vector<double> w, v;
  for (int i = 1; i <= 40000; ++i) { w.push_back(i * 1e-4); v.push_back(s(i * 1e-4)); }
  const auto m = sw::moments_from_table(w, v);
  // trapezoid rule (h = 1e-4 rad/s) against Gauss-Kronrod over the same truncated range
  EXPECT_NEAR(m.m0 / sw::spectral_moment(s, 0, 1e-4, 4.0), 1.0, 1e-8);
  EXPECT_NEAR(m.m2 / sw::spectral_moment(s, 2, 1e-4, 4.0), 1.0, 1e-8);
  EXPECT_NEAR(sw::significant_height(m), 4.0 * std::sqrt(m.m0) , 0);
  // Most probable maximum in N cycles: N P(a_mpm) = 1 (Rayleigh)
  const double a = sw::most_probable_maximum(m, 3 * 3600.0);
  const double n = 3 * 3600.0 / sw::zero_crossing_period(m);
  EXPECT_NEAR(n * sw::exceedance_probability(m, a), 1.0, 1e-12);
  EXPECT_NEAR(sw::exceedance_probability(m, sw::significant_amplitude(m)), std::exp(-2.0), 1e-15);
}

TEST(MotionSicknessIncidence, FormulaValues) {
  // At omega = 1 rad/s, mu_MSI = -0.819: a_v = g 10^-0.819 gives 50 %; +0.4 decades gives Phi(1).
  EXPECT_NEAR(sw::motion_sickness_incidence(g * std::pow(10.0, -0.819), 1.0), 50.0, 1e-10);
  EXPECT_NEAR(sw::motion_sickness_incidence(g * std::pow(10.0, -0.419), 1.0), 84.1344746, 1e-6);
  // Sensitivity peaks at 1 rad/s: symmetric in log10 omega
  EXPECT_NEAR(sw::motion_sickness_incidence(1.0, 2.0), sw::motion_sickness_incidence(1.0, 0.5), 1e-10);
  EXPECT_LT(sw::motion_sickness_incidence(1.0, 2.0), sw::motion_sickness_incidence(1.0, 1.0));
  sw::SpectralMoments acc;
  acc.m0 = 1.0; acc.m2 = 1.0;
  EXPECT_NEAR(sw::motion_sickness_incidence(acc), sw::motion_sickness_incidence(std::sqrt(2 / kPi), 1.0), 1e-12);
}

TEST(Operability, UnitResponseIsOperableWhereHsOverFourIsBelowTheLimit) {
  sw::ScatterDiagram sc;
  sc.hs = {0.5, 1.5, 2.5, 3.5};
  sc.tp = {6.0, 9.0};
  sc.probability = {10, 20, 30, 15, 5, 10, 5, 5};
  const auto one = sw::constant_transfer_function("zeta", 1.0, 1e-3, 40.0, 0.0);
  auto factory = [](double hs, double tp) -> std::unique_ptr<sw::WaveSpectrum> {
    return std::make_unique<sw::PiersonMoskowitz>(hs, tp);
  };
  // RMS = Hs/4 (to the truncation of the table at 40 rad/s): limit 0.5 m admits Hs <= 2 m.
  const auto r = sw::operability(sc, factory, {one}, {{0, 0.5}}, 0.0, kPi);
  EXPECT_NEAR(r.percent, 100.0 * 75.0 / 100.0, 1e-12);
  EXPECT_NEAR(r.worst_ratio[0], 0.5 / 4 / 0.5, 1e-5);
}

TEST(Statistics, OchiSlammingAndDeckWetness) {
  // Ochi (1964): Rayleigh exceedance of the freeboard by the relative motion; slamming needs
  // both draft emergence and a relative velocity above threshold (independent Gaussian r, rdot).
  sw::SpectralMoments rel;
  rel.m0 = 2.0;  // m^2
  rel.m2 = 0.8;  // m^2/s^2
  EXPECT_NEAR(sw::deck_wetness_probability(rel, 2.0), std::exp(-1.0), 1e-15);
  const double v = sw::ochi_threshold_velocity(158.5);  // 520 ft: 3.67 m/s = 12 ft/s (Ochi's value)
  EXPECT_NEAR(v / 0.3048, 12.0, 0.05);
  EXPECT_NEAR(sw::slamming_probability(rel, 2.0, v), std::exp(-1.0) * std::exp(-v * v / 1.6), 1e-15);
  EXPECT_NEAR(sw::events_per_hour(rel, 0.5), 3600 * 0.5 / (2 * kPi * std::sqrt(2.0 / 0.8)), 1e-10);
}
