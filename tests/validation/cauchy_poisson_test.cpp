// Exact linear Cauchy-Poisson field of the parabolic crater (seed 000 eq. 51; Kajiura 1963)
// against (a) its own initial condition at t = 0 (the Hankel-transform identity), (b) the
// stationary-phase far field (eq. 52 with the square root restored), (c) the deep-water limit of
// the finite-depth code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/waves/explosion.hpp"

namespace sw = seakeep::waves;
constexpr double g = 9.80665;

TEST(CauchyPoisson, ReproducesTheCraterAtTimeZero) {
  const sw::Crater c{100.0, 5.0};
  for (double q : {0.3, 0.5, 0.7}) EXPECT_NEAR(sw::exact_elevation(c, q * 100.0, 0.0), 5.0 * (2 * q * q - 1), 5.0 * 2e-4) << q;
  for (double q : {1.5, 3.0, 10.0}) EXPECT_NEAR(sw::exact_elevation(c, q * 100.0, 0.0), 0.0, 5.0 * 2e-4) << q;
}

namespace {
struct Comparison {
  double peak_exact = 0, peak_far = 0, worst = 0, worst_second_order = 0, worst_rim = 0, worst_asymptotic = 0;
};
constexpr double kDeep = std::numeric_limits<double>::infinity();
// Around the arrival of the maximum wave (k R0 = 4.2, t = r / c_g) +- 2 periods, `per_period`
// samples a period: eq. 52 (far_field_elevation), the second-order rim waves, the rim waves to
// fourth order and the default far field (far_field_elevation_asymptotic) against the exact integral.
Comparison compare(const sw::Crater& c, double r, double depth = kDeep, int per_period = 40) {
  const double k = sw::j3_first_maximum_argument() / c.radius;
  const double t_peak = r / seakeep::core::group_velocity(k, depth);
  const double period = 2 * M_PI / seakeep::core::omega_from_wavenumber(k, depth);
  Comparison out;
  for (int i = -2 * per_period; i <= 2 * per_period; ++i) {
    const double t = t_peak + i * period / per_period;
    const double e = sw::exact_elevation(c, r, t, depth), f = sw::far_field_elevation(c, r, t, depth);
    out.peak_exact = std::max(out.peak_exact, std::abs(e));
    out.peak_far = std::max(out.peak_far, std::abs(f));
    out.worst = std::max(out.worst, std::abs(e - f));
    out.worst_second_order = std::max(out.worst_second_order, std::abs(e - sw::far_field_elevation_second_order(c, r, t, depth)));
    out.worst_rim = std::max(out.worst_rim, std::abs(e - sw::far_field_elevation_rim_waves(c, r, t, depth)));
    out.worst_asymptotic = std::max(out.worst_asymptotic, std::abs(e - sw::far_field_elevation_asymptotic(c, r, t, depth)));
  }
  return out;
}
}  // namespace

TEST(CauchyPoisson, StationaryPhasePacketPeakWithinTwoPercentBeyondTenRadii) {
  const sw::Crater c{1.0, 1.0};
  const auto a = compare(c, 10.0), b = compare(c, 20.0);
  std::printf("r/R0 = 10: packet peak exact %.6f, stationary phase %.6f (%.3f %%); pointwise worst %.1f %% of peak\n",
              a.peak_exact, a.peak_far, 100 * (a.peak_far / a.peak_exact - 1), 100 * a.worst / a.peak_exact);
  std::printf("r/R0 = 20: packet peak exact %.6f, stationary phase %.6f (%.3f %%); pointwise worst %.1f %% of peak\n",
              b.peak_exact, b.peak_far, 100 * (b.peak_far / b.peak_exact - 1), 100 * b.worst / b.peak_exact);
  EXPECT_NEAR(a.peak_far / a.peak_exact, 1.0, 0.02);
  EXPECT_NEAR(b.peak_far / b.peak_exact, 1.0, 0.02);
  // eq. 52's leading-order phase error makes the pointwise difference decay like R0 / r:
  // halving from r/R0 = 10 to 20 (measured 25 % and 13 % of the peak; 3 % at r/R0 = 80).
  EXPECT_NEAR((a.worst / a.peak_exact) / (b.worst / b.peak_exact), 2.0, 0.3);
  // Second-order stationary phase on the two crater-rim waves (explosion.hpp): measured 3.58 % of
  // the peak at r/R0 = 10 and 0.27 % at 20 (the plain second order about k r - omega t, with
  // J3(kR0) as the amplitude, gave 7.5 % and 1.4 %).
  std::printf("second-order stationary phase, pointwise worst: r/R0 = 10: %.2f %%, r/R0 = 20: %.2f %% of peak\n",
              100 * a.worst_second_order / a.peak_exact, 100 * b.worst_second_order / b.peak_exact);
  EXPECT_LT(b.worst_second_order / b.peak_exact, 0.005);
  EXPECT_LT(a.worst_second_order / a.peak_exact, 0.05);
  // faster than (R0/r)^2 (the residual is of third order)
  EXPECT_GT((a.worst_second_order / a.peak_exact) / (b.worst_second_order / b.peak_exact), 8.0);
  // the peak itself is eta0 R0 sqrt(2) J3max / r (eq. 54)
  EXPECT_NEAR(a.peak_exact / (std::sqrt(2.0) * sw::j3_first_maximum_value() / 10.0), 1.0, 0.02);
}

// Acceptance (issue 7): the far field (far_field_elevation_asymptotic, 3 corrections) within 2 % of
// the packet peak pointwise for every r/R0 >= 10. Measured at 12 samples a period (docs/waves.md):
// 0.16, 0.077, 0.032, 0.010, 0.0006 % at r/R0 = 10, 12, 15, 20, 40 (deep water).
TEST(CauchyPoisson, AsymptoticFarFieldWithinTwoPercentPointwiseBeyondTenRadii) {
  const sw::Crater c{1.0, 1.0};
  double previous = 1.0;
  for (double r : {10.0, 12.0, 15.0, 20.0, 40.0}) {
    const auto a = compare(c, r, kDeep, 12);
    const double rel = a.worst_asymptotic / a.peak_exact;
    std::printf("deep, r/R0 = %4.0f: far field %.4f %%, rim waves alone %.4f %%, eq. 52 %.1f %% of the packet peak\n", r,
                100 * rel, 100 * a.worst_rim / a.peak_exact, 100 * a.worst / a.peak_exact);
    EXPECT_LT(rel, 0.02) << r;
    EXPECT_LT(rel, 0.005) << r;  // measured margin: 0.16 % at r/R0 = 10
    EXPECT_LT(a.worst_rim / a.peak_exact, 0.01) << r;  // the rim waves alone in the main packet (0.26 % at 10)
    EXPECT_LT(rel, previous) << r;  // an asymptotic expansion in R0 / r: the error falls with range
    EXPECT_LT(rel, 0.1 * a.worst / a.peak_exact) << r;  // and is far below eq. 52's
    previous = rel;
  }
  // each further term helps at r/R0 = 10 (measured 1.7, 0.57, 0.16 % for 1, 2, 3 corrections)
  const double r = 10.0;
  const double k = sw::j3_first_maximum_argument(), t0 = r / seakeep::core::group_velocity(k, kDeep);
  const double period = 2 * M_PI / std::sqrt(g * k);
  double worst[4] = {0, 0, 0, 0}, peak = 0;
  for (int i = -20; i <= 20; ++i) {
    const double t = t0 + i * 0.1 * period;
    const double e = sw::exact_elevation(c, r, t);
    peak = std::max(peak, std::abs(e));
    for (int j = 1; j <= 3; ++j) worst[j] = std::max(worst[j], std::abs(e - sw::far_field_elevation_asymptotic(c, r, t, kDeep, g, j)));
  }
  EXPECT_GT(worst[1], worst[2]);
  EXPECT_GT(worst[2], worst[3]);
  EXPECT_LT(worst[2] / peak, 0.02);  // third order alone already meets the acceptance
  // The whole record from 0.3 t_peak (leading long waves, k R0 ~ 0.4, where the rim-wave
  // expansion alone fails: there the single J3 wave is picked) to 2 t_peak: measured 0.12 %.
  double wide = 0;
  for (double t = 0.3 * t0; t <= 2 * t0; t += period / 4)
    wide = std::max(wide, std::abs(sw::exact_elevation(c, r, t) - sw::far_field_elevation_asymptotic(c, r, t)));
  std::printf("deep, r/R0 = 10, t = 0.3-2 t_peak: far field %.3f %% of the packet peak\n", 100 * wide / peak);
  EXPECT_LT(wide / peak, 0.02);
  // one correction of the rim waves is the second-order formula
  EXPECT_DOUBLE_EQ(sw::far_field_elevation_rim_waves(c, r, t0, kDeep, g, 1), sw::far_field_elevation_second_order(c, r, t0));
  EXPECT_THROW(sw::far_field_elevation_asymptotic(c, r, t0, kDeep, g, 5), seakeep::core::InputError);
  EXPECT_EQ(sw::far_field_elevation_asymptotic(c, 0.9, t0), 0.0);  // inside the crater
}

TEST(CauchyPoisson, DeepWaterLimitOfTheFiniteDepthCode) {
  const sw::Crater c{1.0, 1.0};
  for (double t : {8.0, 12.0, 13.2, 16.0}) {
    const double deep = sw::exact_elevation(c, 10.0, t), finite = sw::exact_elevation(c, 10.0, t, 1e4);
    EXPECT_NEAR(finite, deep, 1e-9) << t;
    EXPECT_NEAR(sw::far_field_elevation(c, 10.0, t, 1e4), sw::far_field_elevation(c, 10.0, t), 1e-10) << t;
  }
}

TEST(CauchyPoisson, FiniteDepthFarFieldAgreesWithTheExactFieldAtIntermediateDepth) {
  // d = 0.5 R0 (k_max d = 2.1: intermediate depth at the main packet)
  const sw::Crater c{1.0, 1.0};
  const auto a = compare(c, 20.0, 0.5);
  std::printf("d = 0.5 R0, r/R0 = 20: packet peak exact %.6f, stationary phase %.6f; second order pointwise %.2f %%\n",
              a.peak_exact, a.peak_far, 100 * a.worst_second_order / a.peak_exact);
  EXPECT_NEAR(a.peak_far / a.peak_exact, 1.0, 0.02);
  EXPECT_LT(a.worst_second_order / a.peak_exact, 0.02);
  // the default far field at r/R0 = 10 and 12 in the main packet (measured 0.11 and 0.012 % at
  // d = 0.5 R0, 0.14 and 0.062 % at d = R0, 12 samples a period)
  for (double d : {0.5, 1.0})
    for (double r : {10.0, 12.0}) {
      const auto b = compare(c, r, d, 12);
      std::printf("d = %.1f R0, r/R0 = %.0f: far field %.4f %%, eq. 52 %.1f %% of the packet peak\n", d, r,
                  100 * b.worst_asymptotic / b.peak_exact, 100 * b.worst / b.peak_exact);
      EXPECT_LT(b.worst_asymptotic / b.peak_exact, 0.02) << d << " " << r;
      EXPECT_LT(b.worst_asymptotic / b.peak_exact, 0.005) << d << " " << r;
    }
  // from the arrival of the shallow-water front of the near rim, t = (r + R0)/sqrt(g d), to 2 t_peak
  // at r/R0 = 10, d = 0.5 R0 (measured 1.87 % at 4 samples a period, worst at the front, where
  // the stationary points of both expansions approach the caustic psi'' = 0 at c_g = sqrt(g d))
  {
    const double k = sw::j3_first_maximum_argument(), d = 0.5, r = 10.0;
    const double tp = r / seakeep::core::group_velocity(k, d);
    const double period = 2 * M_PI / seakeep::core::omega_from_wavenumber(k, d);
    double peak = 0, wide = 0;
    for (double t = (r + 1.0) / std::sqrt(g * d); t <= 2 * tp; t += period / 4) {
      const double e = sw::exact_elevation(c, r, t, d);
      peak = std::max(peak, std::abs(e));
      wide = std::max(wide, std::abs(e - sw::far_field_elevation_asymptotic(c, r, t, d)));
    }
    std::printf("d = 0.5 R0, r/R0 = 10, front to 2 t_peak: far field %.3f %% of the packet peak\n", 100 * wide / peak);
    EXPECT_LT(wide / peak, 0.02);
  }
  // No waves ahead of the shallow-water speed sqrt(g d) in the far field.
  EXPECT_EQ(sw::far_field_elevation(c, 20.0, 20.0 / std::sqrt(g * 0.5) * 0.99, 0.5), 0.0);
  EXPECT_EQ(sw::far_field_elevation_asymptotic(c, 20.0, 19.0 / std::sqrt(g * 0.5) * 0.99, 0.5), 0.0);
}
