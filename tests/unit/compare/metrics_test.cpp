// Alignment and metrics (compare/align.hpp, compare/metrics.hpp) on synthetic measured data made
// from the known transfer function of synthetic.hpp with known perturbations: the metrics equal
// their definitions (docs/compare.md, Metrics) evaluated on the known values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "seakeep/compare/metrics.hpp"
#include "seakeep/core/error.hpp"
#include "synthetic.hpp"

using namespace seakeep;
using namespace seakeep::compare;
using test::grid_omega;
using test::heave_h;
using test::kPiT;

namespace {

// Measured points at the grid nodes k = 2, 4, ..., 18 (omega 0.6 ... 1.4 rad/s).
constexpr int kNodes[9] = {2, 4, 6, 8, 10, 12, 14, 16, 18};
constexpr double kEps[9] = {0.05, -0.03, 0.10, 0.30, -0.20, 0.0, 0.02, -0.04, 0.01};  // relative amplitude errors
constexpr double kDelta[9] = {5.0, -5.0, 10.0, 0.0, -20.0, 15.0, 0.0, 3.0, -3.0};    // measured phase - true phase [deg]

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// heave[m/m] with phase lead, and pitch per wave slope, at Fn 0, head seas.
std::string synthetic_measured(const std::string& extra_meta = "", const std::string& extra_rows = "") {
  std::string t = "@format = seakeep-measured 1\n@length = 3 m\n@g = 9.81\n@rho = 1000\n@volume = 0.078\n" + extra_meta +
                  "froude,heading,omega,heave[m/m],heave_phase[deg_lead],pitch[per_k_zeta]\n";
  for (int i = 0; i < 9; ++i) {
    const double w = grid_omega(kNodes[i]);
    const auto h = heave_h(w);
    const double k = w * w / 9.81;
    t += "0,180," + number(w) + "," + number(std::abs(h) * (1.0 + kEps[i])) + "," +
         number(std::arg(h) * 180.0 / kPiT + kDelta[i]) + "," + number(0.3 * std::abs(h) / k * (1.0 + kEps[i])) + "\n";
  }
  return t + extra_rows;
}

MeasuredFile parse(const std::string& text) {
  std::istringstream in(text);
  return parse_measured(in, "m.csv");
}

}  // namespace

TEST(CompareMetrics, SyntheticCurveGivesTheMetricsOfItsKnownPerturbations) {
  const auto predicted = test::synthetic_prediction();
  const Alignment a = align(parse(synthetic_measured()), predicted, {});
  ASSERT_EQ(a.curves.size(), 2u);
  for (int curve = 0; curve < 2; ++curve) {
    const AlignedCurve& c = a.curves[curve];
    const CurveMetrics m = compute_metrics(c);
    // The values the metrics must see: predicted p_i = |H| (heave) or 0.3 |H| / k (pitch per
    // wave slope), measured m_i = p_i (1 + eps_i).
    double p[9], mv[9];
    for (int i = 0; i < 9; ++i) {
      const double w = grid_omega(kNodes[i]);
      p[i] = curve == 0 ? std::abs(predicted.conditions[0].values.at("heave")[kNodes[i]])
                        : std::abs(predicted.conditions[0].values.at("pitch")[kNodes[i]]) / (w * w / 9.81);
      mv[i] = p[i] * (1.0 + kEps[i]);
      EXPECT_NEAR(c.points[i].predicted, p[i], 1e-12 * p[i]);
      EXPECT_NEAR(c.points[i].measured, mv[i], 1e-12 * mv[i]);
    }
    const int peak = static_cast<int>(std::max_element(mv, mv + 9) - mv);
    double sum2 = 0.0, worst = 0.0;
    for (int i = 0; i < 9; ++i) {
      sum2 += (p[i] - mv[i]) * (p[i] - mv[i]);
      worst = std::max(worst, std::abs(p[i] - mv[i]));
    }
    EXPECT_EQ(m.points, 9);
    EXPECT_NEAR(m.measured_peak, mv[peak], 1e-12);
    EXPECT_NEAR(m.rms_error_rel, std::sqrt(sum2 / 9.0) / mv[peak], 1e-12);
    EXPECT_NEAR(m.max_error_rel, worst / mv[peak], 1e-12);
    // Predicted peak: the largest grid value inside [0.6, 1.4].
    double best = 0.0, best_w = 0.0;
    for (int k = 2; k <= 18; ++k) {
      const double w = grid_omega(k);
      const double v = curve == 0 ? std::abs(heave_h(w)) : 0.3 * std::abs(heave_h(w)) / (w * w / 9.81);
      if (v > best) {
        best = v;
        best_w = w;
      }
    }
    ASSERT_TRUE(m.peak_x_shift && m.peak_ratio);
    EXPECT_NEAR(*m.peak_x_measured, grid_omega(kNodes[peak]), 1e-15);
    EXPECT_NEAR(*m.peak_x_shift, best_w - grid_omega(kNodes[peak]), 1e-12);
    EXPECT_NEAR(*m.peak_ratio, best / mv[peak], 1e-10);
    EXPECT_FALSE(m.peak_at_edge);
    if (curve == 0) {
      // heave: the +30 % point at 0.9 rad/s outgrows the -20 % point at resonance: the measured
      // peak moves to 0.9, the predicted stays at omega_n = 1 (|H| = 1/(2 zeta) = 5).
      EXPECT_NEAR(*m.peak_x_shift, 0.1, 1e-12);
      EXPECT_NEAR(*m.peak_ratio, 5.0 / (std::abs(heave_h(0.9)) * 1.3), 1e-10);
      double s = 0.0, s2 = 0.0, big = 0.0;
      for (double d : kDelta) {
        s -= d;  // error = predicted - measured = -delta
        s2 += d * d;
        big = std::max(big, std::abs(d));
      }
      ASSERT_TRUE(m.phase_rms_error_deg.has_value());
      EXPECT_EQ(m.phase_points, 9);
      EXPECT_NEAR(*m.phase_rms_error_deg, std::sqrt(s2 / 9.0), 1e-10);
      EXPECT_NEAR(*m.phase_mean_error_deg, s / 9.0, 1e-10);
      EXPECT_NEAR(*m.phase_max_error_deg, big, 1e-10);
    } else {
      EXPECT_FALSE(m.phase_rms_error_deg.has_value());
    }
  }
}

TEST(CompareMetrics, InterpolatesLinearlyBetweenPredictedFrequencies) {
  // a33 = 40 + 20 omega is linear in omega sqrt(L/g): interpolation is exact anywhere; A33/(rho V)
  // at omega = 0.625 is (40 + 12.5) / (1000 * 0.078).
  const std::string text = "@format = seakeep-measured 1\n@length = 3 m\n@g = 9.81\n@rho = 1000\n@volume = 0.078\n"
                           "froude,heading,omega,a33[nd_rho_V]\n0,180,0.625,0.7\n0,180,1.2345,0.8\n";
  const Alignment a = align(parse(text), test::synthetic_prediction(), {});
  ASSERT_EQ(a.curves.size(), 1u);
  EXPECT_NEAR(a.curves[0].points[0].predicted, 52.5 / 78.0, 1e-14);
  EXPECT_NEAR(a.curves[0].points[1].predicted, (40.0 + 20.0 * 1.2345) / 78.0, 1e-14);
  EXPECT_NEAR(a.curves[0].points[0].measured, 0.7, 1e-15);
}

TEST(CompareMetrics, PointAccelerationInUnitsOfG) {
  // vertical_acceleration@1 = omega^2 |H| m/s^2 per m; in g/m divided by g = 9.81 of the file.
  const std::string text = "@format = seakeep-measured 1\n@length = 3 m\n@g = 9.81\n@heading = 180\n@froude = 0\n"
                           "omega,vertical_acceleration@1[g/m],vertical_acceleration@1_phase[deg_lead]\n1.0,0.5,0\n";
  const Alignment a = align(parse(text), test::synthetic_prediction(), {});
  ASSERT_EQ(a.curves.size(), 1u);
  EXPECT_NEAR(a.curves[0].points[0].predicted, std::abs(heave_h(1.0)) / 9.81, 1e-13);
  // -omega^2 H at omega_n: H = 1/(2 i zeta) = -5 i, so the acceleration 5 i leads the wave by 90 deg.
  EXPECT_NEAR(*a.curves[0].points[0].predicted_phase, 90.0, 1e-9);
}

TEST(CompareMetrics, EncounterFrequencyAbscissaAtSpeedMapsBackToTheWaveFrequency) {
  // Fn 0.3 head seas: the measured omega_e sqrt(L/g) of each node maps back to that node.
  const double fn = 0.3, u = fn * std::sqrt(9.81 * 3.0);
  std::string text = "@format = seakeep-measured 1\n@length = 3 m\n@g = 9.81\n@heading = 180\n@froude = 0.3\n"
                     "omega_e_sqrt_L_over_g,heave[m/m]\n";
  for (int k : {4, 10, 16}) {
    const double w = grid_omega(k);
    text += number(wave_point(w, u, kPiT, 9.81).omega_e * std::sqrt(3.0 / 9.81)) + "," + number(std::abs(heave_h(w))) + "\n";
  }
  const Alignment a = align(parse(text), test::synthetic_prediction(u), {});
  const CurveMetrics m = compute_metrics(a.curves[0]);
  EXPECT_LT(m.rms_error_rel, 1e-9);
  EXPECT_NEAR(a.curves[0].points[1].x, wave_point(1.0, u, kPiT, 9.81).omega_e * std::sqrt(3.0 / 9.81), 1e-12);
}

TEST(CompareMetrics, PointsOutsideThePredictionAreRefusedOrDroppedNeverExtrapolated) {
  const std::string text = synthetic_measured("", "0,180,1.6,0.5,0,0.5\n");  // 1.6 rad/s > 1.5, line 16
  try {
    align(parse(text), test::synthetic_prediction(), {});
    FAIL() << "extrapolated";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), "m.csv:16");
    EXPECT_EQ(e.field(), "omega");
    EXPECT_NE(std::string(e.what()).find("outside the predicted range"), std::string::npos) << e.what();
  }
  AlignOptions drop;
  drop.drop_outside = true;
  const Alignment a = align(parse(text), test::synthetic_prediction(), drop);
  const CurveMetrics m = compute_metrics(a.curves[0]);
  EXPECT_EQ(m.points, 9);
  EXPECT_EQ(m.outside, 1);
  ASSERT_EQ(a.curves[0].outside_lines.size(), 1u);
  EXPECT_EQ(a.curves[0].outside_lines[0], 16);
}

TEST(CompareMetrics, ConditionWithoutPredictionIsRefusedWithTheReason) {
  std::string text = synthetic_measured();
  text.replace(text.find("\n0,180,"), 7, "\n0.2,180,");  // first row at Fn 0.2
  try {
    align(parse(text), test::synthetic_prediction(), {});
    FAIL() << "aligned Fn 0.2 with a Fn 0 prediction";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), "m.csv:7");
    EXPECT_NE(std::string(e.what()).find("no predicted condition at Fn 0.200"), std::string::npos) << e.what();
  }
}

TEST(CompareMetrics, FroudeScalingPresentsFullScaleValuesWithUnchangedRelativeErrors) {
  // lambda = 25: omega / 5, pitch in deg/m / 25, heave unchanged; relative metrics unchanged.
  const std::string text = "@format = seakeep-measured 1\n@length = 3 m\n@g = 9.81\n@scale = 25\n"
                           "froude,heading,omega,heave[m/m],pitch[deg/m]\n0,180,0.8,2.0,30\n0,180,1.0,4.0,80\n0,180,1.2,2.5,40\n";
  const auto predicted = test::synthetic_prediction();
  AlignOptions full;
  full.full_scale = true;
  const Alignment model = align(parse(text), predicted, {}), ship = align(parse(text), predicted, full);
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 3; ++i) {
      const auto& pm = model.curves[c].points[i];
      const auto& ps = ship.curves[c].points[i];
      EXPECT_NEAR(ps.x, pm.x / 5.0, 1e-14);
      const double f = c == 0 ? 1.0 : 1.0 / 25.0;
      EXPECT_NEAR(ps.measured, pm.measured * f, 1e-12 * pm.measured);
      EXPECT_NEAR(ps.predicted, pm.predicted * f, 1e-12 * pm.predicted);
    }
  EXPECT_NEAR(compute_metrics(ship.curves[1]).rms_error_rel, compute_metrics(model.curves[1]).rms_error_rel, 1e-12);
  EXPECT_NEAR(model.curves[1].points[1].predicted, 0.3 * 5.0 * 180.0 / kPiT, 1e-12);  // 0.3 |H(omega_n)| in deg/m
}
