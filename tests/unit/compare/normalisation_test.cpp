// Conversions of compare/normalisation.hpp: every pair of supported normalisations of every
// quantity family, every pair of abscissae and every pair of phase conventions round-trips, and
// each conversion equals the closed form of its definition (docs/compare.md; Journee 1992 for
// nd_rho_V, per_C and per_2pi_zeta_over_L; WAMIT manual ch. 3 for nd_rho_L and nd_rho_g_L;
// deep-water dispersion k = omega^2/g and omega_e = omega - k U cos mu, docs/conventions.md).
#include <gtest/gtest.h>

#include <cmath>

#include "seakeep/compare/normalisation.hpp"
#include "seakeep/core/error.hpp"

using namespace seakeep::compare;

namespace {

constexpr double kPi = 3.14159265358979323846;

ModelDimensions dims() {
  ModelDimensions d;
  d.length = 3.0;
  d.g = 9.81;
  d.rho = 1000.0;
  d.volume = 0.078;
  d.c33 = 6121.4;
  d.c55 = 2835.3;
  return d;
}

// SI value of one unit of `norm`, written out from the definitions in docs/compare.md.
double si_of_unit(const Quantity& q, Norm n, const PointContext& at) {
  const auto& d = at.dims;
  const double L = d.length;
  const int p = q.family == Family::Point ? 0 : (q.i >= 4) + (q.family == Family::AddedMass || q.family == Family::Damping ? (q.j >= 4) : 0);
  switch (n) {
    case Norm::MPerM: return 1.0;
    case Norm::RadPerM: return 1.0;
    case Norm::DegPerM: return kPi / 180.0;
    case Norm::PerKZeta: return at.wave.omega * at.wave.omega / d.g;
    case Norm::Per2PiZetaOverL: return 2.0 * kPi / L;
    case Norm::Si: return 1.0;
    case Norm::NdRhoV:
      return d.rho * d.volume * std::pow(L, p) * (q.family == Family::Damping ? std::sqrt(d.g / L) : 1.0);
    case Norm::NdRhoL: return d.rho * std::pow(L, 3 + p) * (q.family == Family::Damping ? std::abs(at.wave.omega_e) : 1.0);
    case Norm::PerC: return q.i == 3 ? d.c33 : at.wave.omega * at.wave.omega / d.g * d.c55;
    case Norm::NdRhoGL: return d.rho * d.g * std::pow(L, 2 + p);
    case Norm::MPerS2PerM: return 1.0;
    case Norm::GPerM: return d.g;
  }
  return 0.0;
}

std::vector<Quantity> quantities() {
  std::vector<Quantity> qs;
  for (const char* n : {"sway", "heave", "roll", "pitch", "yaw", "a33", "a35", "a53", "a55", "a22", "a44", "b33", "b35",
                        "b55", "b26", "x2", "x3", "x4", "x5", "x6", "heave_motion@1", "vertical_acceleration@2"})
    qs.push_back(*parse_quantity(n));
  return qs;
}

}  // namespace

TEST(CompareNormalisation, EveryPairOfNormalisationsRoundTripsAndMatchesItsDefinition) {
  const double omega = 2.7, speed = 1.627, heading = kPi;  // Wigley III, Fn 0.3, head seas
  const PointContext at{dims(), wave_point(omega, speed, heading, 9.81)};
  int pairs = 0;
  for (const Quantity& q : quantities())
    for (Norm a : allowed_norms(q))
      for (Norm b : allowed_norms(q)) {
        const double v = 0.7319;
        const double in_b = from_canonical(q, b, to_canonical(q, a, v, at), at);
        EXPECT_NEAR(in_b, v * si_of_unit(q, a, at) / si_of_unit(q, b, at), 1e-13 * std::abs(in_b))
            << q.name() << " " << norm_token(a) << " -> " << norm_token(b);
        const double back = from_canonical(q, a, to_canonical(q, b, in_b, at), at);
        EXPECT_NEAR(back, v, 1e-14) << q.name() << " " << norm_token(a) << " <-> " << norm_token(b);
        ++pairs;
      }
  // 2 translations x 1 + 3 rotations x 4^2 + 10 coefficients x 3^2 + (x3, x5) x 3^2 + (x2, x4, x6) x 2^2
  // + a point motion x 1 + a point acceleration x 2^2
  EXPECT_EQ(pairs, 2 + 48 + 90 + 18 + 12 + 1 + 4);
}

TEST(CompareNormalisation, CanonicalFormIsUnchangedByFroudeScaling) {
  // Froude similarity (lambda = 25): omega_s = omega_m / 5, rotations per metre / 25, A lambda^3,
  // B lambda^2.5, forces per metre of wave lambda^2, moments lambda^3.
  const double lambda = 25.0, omega = 2.7, speed = 1.627;
  const ModelDimensions m = dims(), s = m.froude_scaled(lambda);
  const PointContext am{m, wave_point(omega, speed, kPi, m.g)};
  const PointContext as{s, wave_point(omega / std::sqrt(lambda), speed * std::sqrt(lambda), kPi, s.g)};
  auto same = [&](const char* name, Norm norm, double model_value, double ship_value) {
    const Quantity q = *parse_quantity(name);
    EXPECT_NEAR(to_canonical(q, norm, model_value, am), to_canonical(q, norm, ship_value, as), 1e-12 * std::abs(model_value))
        << name << " " << norm_token(norm);
  };
  same("pitch", Norm::RadPerM, 0.5, 0.5 / lambda);
  same("pitch", Norm::DegPerM, 20.0, 20.0 / lambda);
  same("pitch", Norm::PerKZeta, 0.9, 0.9);
  same("heave", Norm::MPerM, 1.1, 1.1);
  same("a33", Norm::Si, 92.0, 92.0 * std::pow(lambda, 3));
  same("b33", Norm::Si, 256.0, 256.0 * std::pow(lambda, 2.5));
  same("b55", Norm::Si, 40.0, 40.0 * std::pow(lambda, 4.5));
  same("x3", Norm::Si, 4978.0, 4978.0 * lambda * lambda);
  same("x5", Norm::Si, 1272.0, 1272.0 * std::pow(lambda, 3));
  same("x3", Norm::PerC, 0.5, 0.5);
  same("b33", Norm::NdRhoL, 0.3, 0.3);
  same("vertical_acceleration@1", Norm::MPerS2PerM, 2.0, 2.0 / lambda);  // a ~ lambda^0 per zeta_a ~ lambda
  same("vertical_acceleration@1", Norm::GPerM, 0.2, 0.2 / lambda);
  same("relative_vertical_motion@3", Norm::MPerM, 1.3, 1.3);
}

TEST(CompareNormalisation, EveryPairOfAbscissaeRoundTrips) {
  const ModelDimensions d = dims();
  const XKind kinds[] = {XKind::Omega, XKind::OmegaE, XKind::Period, XKind::LambdaOverL, XKind::OmegaNd, XKind::OmegaENd};
  for (double heading : {kPi, 0.75 * kPi, 0.5 * kPi})
    for (double speed : {0.0, 1.627})
      for (double omega : {1.5, 2.7, 6.0})
        for (XKind a : kinds)
          for (XKind b : kinds) {
            const double xa = x_from_omega(a, omega, d, speed, heading);
            const double w1 = omega_from_x(a, xa, d, speed, heading, "t", "x");
            const double xb = x_from_omega(b, w1, d, speed, heading);
            const double w2 = omega_from_x(b, xb, d, speed, heading, "t", "x");
            EXPECT_NEAR(x_from_omega(a, w2, d, speed, heading), xa, 1e-12 * xa) << x_name(a) << " <-> " << x_name(b);
          }
  // Closed forms: lambda/L = 2 pi / (omega^2 L / g); head seas omega_e* = omega* + Fn omega*^2.
  const double w = 2.7, wn = w * std::sqrt(d.length / d.g), fn = 0.3, u = fn * std::sqrt(d.g * d.length);
  EXPECT_NEAR(x_from_omega(XKind::LambdaOverL, w, d, 0.0, kPi), 2.0 * kPi / (wn * wn), 1e-14);
  EXPECT_NEAR(x_from_omega(XKind::OmegaENd, w, d, u, kPi), wn + fn * wn * wn, 1e-13);
  EXPECT_NEAR(x_from_omega(XKind::Period, w, d, u, kPi), 2.0 * kPi / w, 1e-15);
}

TEST(CompareNormalisation, EncounterFrequencyOfFollowingSeasIsRefused) {
  // omega_e = omega - omega^2 U / g has two roots for 0 < omega_e < g / (4 U): ambiguous.
  const ModelDimensions d = dims();
  try {
    omega_from_x(XKind::OmegaE, 1.0, d, 1.627, 0.0, "f.csv:9", "omega_e");
    FAIL() << "ambiguous omega_e accepted";
  } catch (const seakeep::core::InputError& e) {
    EXPECT_EQ(e.where(), "f.csv:9");
    EXPECT_EQ(e.field(), "omega_e");
    EXPECT_NE(std::string(e.what()).find("two wave frequencies"), std::string::npos);
  }
  EXPECT_THROW(omega_from_x(XKind::OmegaE, 2.0, d, 1.627, 0.0, "f", "x"), seakeep::core::InputError);  // > g/(4U) = 1.51
}

TEST(CompareNormalisation, EveryPairOfPhaseConventionsRoundTrips) {
  const PhaseNorm all[] = {PhaseNorm::DegLead, PhaseNorm::DegLag, PhaseNorm::RadLead, PhaseNorm::RadLag};
  for (PhaseNorm a : all)
    for (PhaseNorm b : all) {
      const double v = 0.83;
      const double lead = phase_to_lead_deg(a, v);
      EXPECT_NEAR(phase_to_lead_deg(b, phase_from_lead_deg(b, lead)), lead, 1e-13);
      EXPECT_NEAR(phase_from_lead_deg(a, phase_to_lead_deg(b, phase_from_lead_deg(b, lead))), v, 1e-13);
    }
  EXPECT_DOUBLE_EQ(phase_to_lead_deg(PhaseNorm::DegLag, 30.0), -30.0);  // a lag is a negative lead
  EXPECT_NEAR(phase_to_lead_deg(PhaseNorm::RadLead, kPi / 2.0), 90.0, 1e-13);
  EXPECT_DOUBLE_EQ(wrap_deg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(wrap_deg(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(wrap_deg(540.0), 180.0);
}

TEST(CompareNormalisation, MissingDimensionIsNamed) {
  ModelDimensions d = dims();
  d.volume = 0.0;
  const PointContext at{d, wave_point(2.0, 0.0, kPi, d.g)};
  try {
    to_canonical(*parse_quantity("a33"), Norm::Si, 90.0, at, "m.csv:4");
    FAIL() << "canonical A33/(rho V) without a volume";
  } catch (const seakeep::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("volume"), std::string::npos);
  }
}
