// Spectra: m0 = Hs^2/16, peak positions, closed-form period ratios, parameter limits, spreading
// normalisation. References: DNV-RP-C205 (2010) 3.5; Ochi & Hubble (1976); closed-form moments of
// the PM shape m_n = (A/4) B^((n-4)/4) Gamma(1 - n/4).
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/waves/spectrum.hpp"
#include "seakeep/waves/spreading.hpp"

namespace sw = seakeep::waves;
using seakeep::core::kPi;

namespace {
double numerical_peak(const sw::WaveSpectrum& s, double lo, double hi) {
  double best = 0, wbest = lo;
  for (int i = 0; i <= 200000; ++i) {
    const double w = lo + (hi - lo) * i / 200000.0;
    if (s(w) > best) { best = s(w); wbest = w; }
  }
  return wbest;
}
}  // namespace

TEST(PiersonMoskowitz, ZerothMomentIsHsSquaredOverSixteen) {
  for (double tp : {4.0, 8.0, 15.0}) {
    const sw::PiersonMoskowitz s(3.0, tp);
    EXPECT_NEAR(sw::spectral_moment(s, 0) / (9.0 / 16.0), 1.0, 1e-10);
  }
}

TEST(PiersonMoskowitz, PeakAndPeriodRatiosAgreeWithClosedForms) {
  const sw::PiersonMoskowitz s(2.0, 10.0);
  EXPECT_NEAR(numerical_peak(s, 0.3, 1.2), 2 * kPi / 10.0, 1e-5);
  const double m0 = sw::spectral_moment(s, 0), m1 = sw::spectral_moment(s, 1), m2 = sw::spectral_moment(s, 2);
  // Tz = 0.7104 Tp and T1 = 0.7718 Tp (standard PM / Bretschneider values, e.g. DNV-RP-C205 3.5.5.4 with gamma = 1)
  EXPECT_NEAR(2 * kPi * std::sqrt(m0 / m2) / 10.0, sw::pm_tz_over_tp(), 1e-9);
  EXPECT_NEAR(2 * kPi * m0 / m1 / 10.0, sw::pm_t1_over_tp(), 1e-9);
  EXPECT_NEAR(sw::pm_tz_over_tp(), 0.7104, 1e-4);
  EXPECT_NEAR(sw::pm_t1_over_tp(), 0.7718, 1e-4);
}

TEST(Bretschneider, FromTzAndT1ReproduceThePeriodGiven) {
  const auto a = sw::bretschneider_from_tz(4.0, 7.0);
  EXPECT_NEAR(2 * kPi * std::sqrt(sw::spectral_moment(a, 0) / sw::spectral_moment(a, 2)), 7.0, 1e-8);
  const auto b = sw::bretschneider_from_t1(4.0, 8.0);
  EXPECT_NEAR(2 * kPi * sw::spectral_moment(b, 0) / sw::spectral_moment(b, 1), 8.0, 1e-8);
  EXPECT_NEAR(sw::spectral_moment(b, 0), 1.0, 1e-10);
}

TEST(PiersonMoskowitz, FullyDevelopedPeakIsPointFourSqrtGOverHs) {
  // wp = 0.4 sqrt(g/Hs) (Pierson & Moskowitz 1964 with alpha = 0.0081; 0.4012 to 4 digits)
  const auto s = sw::pierson_moskowitz_fully_developed(5.0);
  EXPECT_NEAR(s.peak_frequency() / std::sqrt(9.80665 / 5.0), 0.4012, 1e-4);
}

TEST(Jonswap, GammaOneIsPiersonMoskowitz) {
  sw::JonswapParameters p;
  p.hs = 3.0; p.tp = 9.0; p.gamma = 1.0;
  const sw::Jonswap j(p);
  const sw::PiersonMoskowitz pm(3.0, 9.0);
  for (double w = 0.2; w < 3.0; w += 0.05) EXPECT_DOUBLE_EQ(j(w), pm(w));
}

TEST(Jonswap, DnvNormalisationErrorIsWithinOnePointEightPercent) {
  // DNV-RP-C205: A_gamma = 1 - 0.287 ln gamma is an approximation; measured here over 1 <= gamma <= 7.
  double worst = 0.0;
  for (double gamma = 1.0; gamma <= 7.0; gamma += 0.5) {
    sw::JonswapParameters p;
    p.hs = 2.5; p.tp = 8.0; p.gamma = gamma;
    const double error = sw::spectral_moment(sw::Jonswap(p), 0) / (2.5 * 2.5 / 16.0) - 1.0;
    worst = std::max(worst, std::abs(error));
  }
  EXPECT_LT(worst, 0.018);
  RecordProperty("worst_m0_error", std::to_string(worst));
  std::printf("JONSWAP DNV A_gamma worst m0 error over gamma 1..7: %.4f %%\n", 100 * worst);
}

TEST(Jonswap, RenormalisedZerothMomentIsExactAndPeakStaysAtTp) {
  for (double gamma : {1.0, 2.0, 3.3, 7.0, 20.0}) {
    sw::JonswapParameters p;
    p.hs = 6.0; p.tp = 12.0; p.gamma = gamma; p.renormalise = true;
    const sw::Jonswap j(p);
    EXPECT_NEAR(sw::spectral_moment(j, 0) / (36.0 / 16.0), 1.0, 1e-6) << gamma;
    EXPECT_NEAR(numerical_peak(j, 0.3, 0.8), 2 * kPi / 12.0, 3e-6) << gamma;
  }
}

TEST(Jonswap, RejectsGammaBelowOne) {
  sw::JonswapParameters p;
  p.hs = 1; p.tp = 5; p.gamma = 0.5;
  EXPECT_THROW(sw::Jonswap{p}, seakeep::core::InputError);
  EXPECT_NEAR(sw::dnv_jonswap_gamma(4.0, 6.0), 5.0, 0);    // Tp/sqrt(Hs) = 3 <= 3.6
  EXPECT_NEAR(sw::dnv_jonswap_gamma(1.0, 6.0), 1.0, 0);    // 6 >= 5
  EXPECT_NEAR(sw::dnv_jonswap_gamma(1.0, 4.0), std::exp(5.75 - 4.6), 1e-15);
}

TEST(OchiHubble, MomentsMatchTheGammaFunctionClosedForms) {
  const sw::OchiHubble s({2.0, 0.5, 2.7}, {3.0, 1.0, 1.5});
  for (double n : {0.0, 1.0, 2.0, 4.0}) {
    EXPECT_NEAR(sw::spectral_moment(s, n) / s.exact_moment(n), 1.0, 1e-9) << n;
  }
  EXPECT_NEAR(sw::spectral_moment(s, 0), (4.0 + 9.0) / 16.0, 1e-10);
  EXPECT_NEAR(s.significant_height(), std::sqrt(13.0), 1e-14);
}

TEST(OchiHubble, LambdaOneIsPiersonMoskowitzAndPeakIsAtModalFrequency) {
  const sw::OchiHubble s({2.0, 0.6, 1.0}, {0.0, 1.0, 1.0});
  const sw::PiersonMoskowitz pm(2.0, 2 * kPi / 0.6);
  for (double w = 0.2; w < 3.0; w += 0.1) EXPECT_NEAR(s(w) / pm(w), 1.0, 1e-12);
  const sw::OchiHubble peaky({2.0, 0.6, 5.0}, {0.0, 1.0, 1.0});
  EXPECT_NEAR(peaky.peak_frequency(), 0.6, 1e-7);
  EXPECT_NEAR(numerical_peak(peaky, 0.3, 1.0), 0.6, 1e-5);
}

TEST(Torsethaugen, ZerothMomentAndPeak) {
  double worst = 0.0;
  for (double hs : {2.0, 4.0, 8.0}) {
    for (double tp : {6.0, 9.0, 12.0, 16.0, 20.0}) {
      if (tp < 2 * std::sqrt(hs)) continue;
      const sw::Torsethaugen t(hs, tp);
      const double error = sw::spectral_moment(t, 0) / (hs * hs / 16) - 1.0;
      worst = std::max(worst, std::abs(error));
      const sw::Torsethaugen exact(hs, tp, true);
      EXPECT_NEAR(sw::spectral_moment(exact, 0) / (hs * hs / 16), 1.0, 1e-6);
      // The primary peak is at Tp; the secondary part shifts it by less than 1 %.
      EXPECT_NEAR(exact.peak_frequency() / (2 * kPi / tp), 1.0, 0.01) << hs << " " << tp;
    }
  }
  std::printf("Torsethaugen (report A_gamma) worst m0 error: %.3f %%\n", 100 * worst);
  EXPECT_LT(worst, 0.05);
}

TEST(Spreading, BothFormsIntegrateToOne) {
  for (double n : {1.0, 2.0, 4.0, 10.0}) {
    const sw::CosPowerSpreading d(n);
    const double integral = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
        [&](double t) { return d.density(t); }, -kPi / 2, kPi / 2, 15, 1e-13);
    EXPECT_NEAR(integral, 1.0, 1e-10) << n;
  }
  for (double s : {1.0, 5.0, 15.0, 75.0}) {
    const sw::CosTwoSSpreading d(s);
    const double integral = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
        [&](double t) { return d.density(t); }, -kPi, kPi, 15, 1e-13);
    EXPECT_NEAR(integral, 1.0, 1e-10) << s;
  }
  // cos^2: D = (2/pi) cos^2 (the classical value)
  EXPECT_NEAR(sw::CosPowerSpreading(2).density(0.3), 2 / kPi * std::pow(std::cos(0.3), 2), 1e-15);
  double sum = 0;
  for (const auto& b : sw::discretise(sw::CosTwoSSpreading(10), 17)) sum += b.weight;
  EXPECT_NEAR(sum, 1.0, 1e-14);
}

TEST(Jonswap, ZeroCrossingPeriodMatchesTheDnvFit) {
  // DNV-RP-C205 (2010) 3.5.5.4 polynomial fits for 1 <= gamma <= 7:
  // Tz/Tp = 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3.
  for (double gamma : {1.0, 2.0, 3.3, 5.0, 7.0}) {
    sw::JonswapParameters p;
    p.hs = 3.0; p.tp = 10.0; p.gamma = gamma; p.renormalise = true;
    const sw::Jonswap j(p);
    const double m0 = sw::spectral_moment(j, 0), m2 = sw::spectral_moment(j, 2);
    const double tz = 2 * kPi * std::sqrt(m0 / m2) / 10.0;
    const double g = gamma;
    EXPECT_NEAR(tz, 0.6673 + 0.05037 * g - 0.006230 * g * g + 0.0003341 * g * g * g, 0.005) << gamma;
  }
}
