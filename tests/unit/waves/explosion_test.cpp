// Explosion source correlations and regimes (seed 000 eqs. 53-59), validity refusals, and the
// field seen by a moving craft.
#include <gtest/gtest.h>

#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/waves/explosion.hpp"

namespace sw = seakeep::waves;
using seakeep::core::kPi;
constexpr double ft = sw::kFoot;

TEST(ExplosionSource, IntermediateDepthFactorOfEquationFiftySix) {
  sw::ExplosionInput deep;
  deep.yield_kt = 1.0;
  const double w03 = std::pow(2e6, 0.3);
  sw::ExplosionInput mid = deep;
  mid.water_depth = 3.5 * w03 * ft;  // d / W^0.3 = 3.5 -> 1/2 + 2.5/10 = 0.75
  const auto a = sw::explosion_source(deep), b = sw::explosion_source(mid);
  EXPECT_EQ(b.regime, sw::DepthRegime::Intermediate);
  EXPECT_NEAR(b.depth_factor, 0.75, 1e-12);
  EXPECT_NEAR(sw::maximum_wave(b, 5000).amplitude / sw::maximum_wave(a, 5000).amplitude, 0.75, 1e-12);
  // finite-depth dispersion at k_max d = 0.39 * 3.5 = 1.37: slower than deep water
  EXPECT_LT(sw::maximum_wave(b, 5000).celerity, sw::maximum_wave(a, 5000).celerity);
  sw::ExplosionInput edge = deep;
  edge.water_depth = 6.0 * w03 * ft * (1 + 1e-12);
  EXPECT_EQ(sw::explosion_source(edge).regime, sw::DepthRegime::Deep);  // continuous: factor 1 at d/W^0.3 = 6
}

TEST(ExplosionSource, ShallowWesCorrelationScalesAsRToTheMinusBeta) {
  sw::ExplosionInput in;
  in.yield_kt = 1.0;
  const double w13 = std::cbrt(2e6);
  in.water_depth = 0.4 * w13 * ft;  // d / W^(1/3) = 0.4 (WES range 0.088-0.585)
  const auto s = sw::explosion_source(in);
  ASSERT_EQ(s.regime, sw::DepthRegime::Shallow);
  EXPECT_NEAR(s.beta, 0.83 * std::pow(0.4, 0.07), 1e-14);  // eq. 59
  const auto a = sw::maximum_wave(s, 2000 * ft), b = sw::maximum_wave(s, 4000 * ft);
  EXPECT_NEAR(b.amplitude / a.amplitude, std::pow(2.0, -s.beta), 1e-12);
  // eq. 58 in ft: eta r^beta / W^(beta/3 + 0.25) = 1.44 (d/W^(1/3))^0.93
  EXPECT_NEAR(a.amplitude / ft * std::pow(2000.0, s.beta) / std::pow(2e6, s.beta / 3 + 0.25), 1.44 * std::pow(0.4, 0.93), 1e-9);
  EXPECT_TRUE(std::isnan(a.period));
  EXPECT_NEAR(a.celerity, std::sqrt(9.80665 * in.water_depth) * (1 + a.amplitude / (2 * in.water_depth)), 1e-12);
}

TEST(ExplosionSource, RefusesOutsideTheCorrelationsUnlessAllowed) {
  sw::ExplosionInput in;
  in.yield_kt = 1.0;
  in.water_depth = 0.05 * std::cbrt(2e6) * ft;  // below the WES data (0.088)
  EXPECT_THROW(sw::explosion_source(in), seakeep::core::InputError);
  in.allow_extrapolation = true;
  EXPECT_FALSE(sw::explosion_source(in).warnings.empty());
  sw::ExplosionInput z;
  z.yield_kt = 1.0;
  const double w03 = std::pow(2e6, 0.3);
  z.burst_depth = -0.1 * w03 * ft;
  EXPECT_NEAR(sw::explosion_source(z).kmax_coefficient, 0.44, 0);  // eq. 55, 0 > Z/W^0.3 > -0.25
  z.burst_depth = -1.0 * w03 * ft;
  EXPECT_NEAR(sw::explosion_source(z).kmax_coefficient, 0.39, 0);
  z.burst_depth = -8.0 * w03 * ft;
  EXPECT_THROW(sw::explosion_source(z), seakeep::core::InputError);
  z.burst_depth = 5.0;
  EXPECT_THROW(sw::explosion_source(z), seakeep::core::InputError);
  z.burst_depth = -50.0;
  z.water_depth = 40.0;
  EXPECT_THROW(sw::explosion_source(z), seakeep::core::InputError);  // below the sea bed
}

TEST(ExplosionCraft, StationaryAndRadiallyMovingCraftSeeTheFarField) {
  const sw::Crater c{250.0, 15.0};
  const auto one = sw::constant_transfer_function("zeta", 1.0, 0.0, 100.0, 0.0);
  sw::CraftTrack still{3000.0, 4000.0, 0.0, 0.3};
  const auto rec = sw::explosion_record_at_craft(c, still, {one}, 100.0, 0.5, 400);
  for (std::size_t j = 0; j < 400; j += 17) {
    EXPECT_NEAR(rec.elevation[j], sw::far_field_elevation(c, 5000.0, rec.time[j]), 1e-12);
    EXPECT_NEAR(rec.responses[0][j], rec.elevation[j], 1e-12);
  }
  // Running away from the burst along the radial at 25 m/s: r(t) = 5000 + 25 t; waves from astern
  // (mu = 0), RAO 1 astern and 0.5 ahead (mu = pi) picks the astern value.
  sw::TransferFunction h;
  h.name = "heave";
  h.speed = 25.0;
  h.omega = {0.0, 100.0};
  h.heading = {0.0, kPi};
  h.values = {1.0, 1.0, 0.5, 0.5};
  const double course = std::atan2(4000.0, 3000.0);
  sw::CraftTrack away{3000.0, 4000.0, 25.0, course};
  const auto run = sw::explosion_record_at_craft(c, away, {h}, 100.0, 0.5, 400);
  sw::CraftTrack towards{3000.0, 4000.0, 25.0, course + kPi};
  const auto back = sw::explosion_record_at_craft(c, towards, {h}, 100.0, 0.5, 150);  // r > 1250 m
  for (std::size_t j = 0; j < 400; j += 17) {
    const double t = run.time[j];
    EXPECT_NEAR(run.elevation[j], sw::far_field_elevation(c, 5000.0 + 25.0 * t, t), 1e-9);
    EXPECT_NEAR(run.responses[0][j], run.elevation[j], 1e-9);
  }
  for (std::size_t j = 0; j < 150; j += 7) {
    EXPECT_NEAR(back.elevation[j], sw::far_field_elevation(c, 5000.0 - 25.0 * back.time[j], back.time[j]), 1e-9);
    EXPECT_NEAR(back.responses[0][j], 0.5 * back.elevation[j], 1e-9);
  }
}

// The record at one range through one FFT (exact_elevation_history) against two exact
// references: at t = 0 the initial crater itself, eta0 (2 (r/R0)^2 - 1) inside and 0 outside
// (seed 000 eq. 51; Kajiura 1963), and at later times the direct quadrature exact_elevation, to
// its stated accuracy 1e-4 of the crater height; deep water and 60 m.
TEST(ExplosionHistory, IsTheInitialCraterAndTheExactIntegral) {
  const sw::Crater c{100.0, 5.0};
  for (double r : {30.0, 50.0, 80.0, 150.0, 300.0}) {
    const double dt = std::min(0.25, 0.4 * kPi / sw::history_cutoff_omega(c, r, 60.0));
    const auto h = sw::exact_elevation_history(c, r, dt, static_cast<std::size_t>(60.0 / dt) + 1);
    const double initial = r < c.radius ? c.height * (2.0 * (r / c.radius) * (r / c.radius) - 1.0) : 0.0;
    EXPECT_NEAR(h[0], initial, 1e-5 * c.height) << "r = " << r;
  }
  for (double depth : {std::numeric_limits<double>::infinity(), 60.0}) {
    for (double r : {300.0, 900.0, 2400.0}) {
      const double dt = std::min(0.2, 0.4 * kPi / sw::history_cutoff_omega(c, r, 300.0, depth));
      const auto h = sw::exact_elevation_history(c, r, dt, static_cast<std::size_t>(300.0 / dt) + 1, depth);
      double peak = 0.0;
      for (std::size_t m = 0; m < h.size(); m += h.size() / 25) {
        const double t = static_cast<double>(m) * dt, exact = sw::exact_elevation(c, r, t, depth);
        peak = std::max(peak, std::abs(exact));
        EXPECT_NEAR(h[m], exact, 1e-4 * c.height) << "r = " << r << ", t = " << t << ", depth = " << depth;
      }
      EXPECT_GT(peak, 0.01 * c.height);  // the packet has passed within the record
    }
  }
  // A step too coarse for the waves met is refused, naming the step.
  try {
    (void)sw::exact_elevation_history(c, 150.0, 2.0, 100);
    ADD_FAILURE() << "no refusal";
  } catch (const seakeep::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dt"), std::string::npos) << e.what();
  }
}
