// Foil element terms (foils/foil_terms.hpp): hand calculations, identities and symmetries.
#include "seakeep/foils/foil_terms.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/foils/theodorsen.hpp"
#include "seakeep/foils/viscous.hpp"

namespace seakeep::foils {
namespace {

using cd = std::complex<double>;
using core::kPi;
constexpr double kRho = 1025.0, kG = 9.80665;

FoilElement horizontal(double x, double y, double z, double span = 4.0, double chord = 1.0) {
  FoilElement e;
  e.name = "foil";
  e.span = span;
  e.chord = chord;
  e.x = x;
  e.y = y;
  e.z = z;
  e.dihedral = 0.0;
  return e;
}

FoilConditions conditions(double omega, double heading_deg, core::Vector6cd motion = core::Vector6cd::Zero()) {
  FoilConditions c;
  c.omega = omega;
  c.heading = heading_deg * kPi / 180.0;
  c.motion = motion;
  c.rho = kRho;
  c.g = kG;
  return c;
}

template <class M>
double max_abs(const M& m) {
  return m.cwiseAbs().maxCoeff();
}

void expect_same(const core::ForceContribution& a, const core::ForceContribution& b, double rel) {
  EXPECT_LE(max_abs(a.added_mass - b.added_mass), rel * max_abs(a.added_mass));
  EXPECT_LE(max_abs(a.damping - b.damping), rel * max_abs(a.damping) + 1e-300);
  EXPECT_LE(max_abs(a.stiffness - b.stiffness), rel * max_abs(a.stiffness) + 1e-300);
  EXPECT_LE(max_abs(a.force - b.force), rel * max_abs(a.force));
}

// Equivalent linearisation (report eq. 11b): b1 |v| v and (8/(3 pi)) b1 V v dissipate the same
// energy per cycle for v = V cos(omega t): int |cos|^3 = 8/3 against pi int cos^2 / pi.
TEST(EquivalentLinearisation, EnergyPerCycleIdentity) {
  const double b1 = 3.7, amplitude = 0.8, omega = 1.3, period = 2.0 * kPi / omega;
  const int n = 200000;
  double quadratic = 0.0, linear = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = amplitude * std::cos(omega * period * (i + 0.5) / n);
    quadratic += b1 * std::abs(v) * v * v;
    linear += kEquivalentLinear * b1 * amplitude * v * v;
  }
  EXPECT_NEAR(quadratic / linear, 1.0, 1e-9);
}

// The same identity through an element: heave, roll and pitch of an off-centre horizontal foil
// with phase differences, so |v| varies along the span. The mean power of the linearised damping,
// (omega^2 / 2) Re(eta^H B eta), equals the span and time average of the quadratic drag power
// (1/2) rho C_D c |v_N| v_N^2 (every mode here meets the element at >= 40 deg: C_D = 1.17).
TEST(EquivalentLinearisation, ElementDissipatesLikeQuadraticDrag) {
  const FoilElement e = horizontal(-3.0, 2.0, -0.5);
  ASSERT_EQ(hoerner_drag(mode_angle_of_attack(e, 3)), 1.17);
  core::Vector6cd eta = core::Vector6cd::Zero();
  eta(2) = cd(0.4, 0.1);
  eta(3) = cd(0.02, -0.05);
  eta(4) = cd(-0.01, 0.015);
  const double w = 0.9;
  const core::ForceContribution f = element_zero_speed(e, conditions(w, 90.0, eta));
  const double p_linear = 0.5 * w * w * (eta.adjoint() * f.damping.cast<cd>() * eta)(0).real();
  // Generalised normal N(y') (foil_terms.hpp) and a midpoint rule in y' and t.
  const int ny = 4000, nt = 720;
  double p_quadratic = 0.0;
  for (int i = 0; i < ny; ++i) {
    const double yp = e.span * ((i + 0.5) / ny - 0.5);
    const cd vn = cd(0.0, w) * (eta(2) + (e.y + yp) * eta(3) - e.x * eta(4));
    for (int j = 0; j < nt; ++j) {
      const double v = (vn * std::exp(cd(0.0, 2.0 * kPi * (j + 0.5) / nt))).real();
      p_quadratic += 0.5 * kRho * 1.17 * e.chord * std::abs(v) * v * v;
    }
  }
  p_quadratic *= e.span / ny / nt;
  EXPECT_NEAR(p_linear / p_quadratic, 1.0, 1e-5);
}

// Single horizontal element in heave: A33 = rho pi c^2 s / 4 times the span factor AR/(AR + 3);
// damping by hand: (4 / (3 pi)) rho C_D c s omega |eta3| with C_D = 1.17 (alpha = 90 deg).
TEST(SingleElement, HeaveAddedMassAndDampingByHand) {
  FoilSystem sys;
  sys.elements.push_back(horizontal(0.0, 0.0, -2.0, 4.0, 1.0));
  core::Vector6cd eta = core::Vector6cd::Zero();
  eta(2) = 0.3;
  const double w = 1.1;
  const auto parts = foil_contributions(sys, conditions(w, 180.0, eta), -1.0);
  ASSERT_EQ(parts.size(), 1u);
  const double ar = 4.0, factor = ar / (ar + 3.0);
  const double q1 = kRho * kPi * 1.0 * 4.0 / 4.0;
  EXPECT_NEAR(parts[0].added_mass(2, 2), q1 * factor, 1e-12 * q1);
  const double b33 = 4.0 / (3.0 * kPi) * kRho * 1.17 * 1.0 * 4.0 * w * 0.3 * factor;
  EXPECT_NEAR(parts[0].damping(2, 2), b33, 1e-12 * b33);
  // Pitch: rotary inertia of the chord Q1 c^2 / 32 (Wendel) about the element's own axis.
  EXPECT_NEAR(parts[0].added_mass(4, 4), q1 * factor / 32.0, 1e-12 * q1);
  // Roll: Q1 s^2 / 12 from the spanwise variation (report A4').
  EXPECT_NEAR(parts[0].added_mass(3, 3), q1 * factor * 16.0 / 12.0, 1e-12 * q1);
  // Surge: nothing (report eq. 21a, 28a).
  EXPECT_EQ(parts[0].added_mass.row(0).cwiseAbs().sum() + parts[0].damping.row(0).cwiseAbs().sum(), 0.0);
}

// Head seas on a horizontal element on the centreline at depth z: the inertial excitation is the
// added mass times the vertical wave acceleration, -omega^2 e^{k z} (crest at O), over the span
// (the spanwise rate G = k (sin G - i sin mu cos G) vanishes); the viscous part adds
// (4/(3 pi)) rho C_D c zeta |w| w with |w| = omega e^{k z}.
TEST(SingleElement, HeadSeaExcitationByHand) {
  const FoilElement e = horizontal(0.0, 0.0, -2.0, 4.0, 1.0);
  FoilConditions c = conditions(0.8, 180.0);
  c.wave_amplitude = 0.5;
  const core::ForceContribution f = element_zero_speed(e, c);
  const double k = 0.64 / kG, ez = std::exp(-2.0 * k);
  const double a = kRho * kPi / 4.0;
  const cd w_n(0.0, 0.8 * ez);  // vertical orbital velocity at the crest passage: i omega e^{kz}
  const cd expected = a * 4.0 * cd(0.0, 0.8) * w_n + 4.0 / (3.0 * kPi) * kRho * 1.17 * 1.0 * 4.0 * 0.5 * std::abs(w_n) * w_n;
  EXPECT_NEAR(std::abs(f.force(2) - expected), 0.0, 1e-12 * std::abs(expected));
}

// A mirrored pair is the element and its image (y -> -y, G -> pi - G) given separately, at zero
// speed (viscous, wave-making) and at forward speed (lift), in oblique seas.
TEST(MirroredPair, EqualsTwoMirroredSingles) {
  FoilElement e = horizontal(-5.0, 1.5, -1.2, 3.0, 0.8);
  e.dihedral = 35.0 * kPi / 180.0;
  e.lift_slope_depth = 0.4;
  FoilElement image = e;
  image.y = -e.y;
  image.dihedral = kPi - e.dihedral;
  FoilSystem pair, singles;
  FoilElement m = e;
  m.mirrored = true;
  pair.elements = {m};
  singles.elements = {e, image};
  core::Vector6cd eta;
  eta << 0.0, cd(0.2, 0.1), cd(0.3, -0.1), cd(0.03, 0.02), cd(0.01, 0.0), cd(0.0, 0.01);
  for (double speed : {0.0, 2.5}) {
    FoilConditions c = conditions(1.0, 135.0, eta);
    c.speed = speed;
    expect_same(total(foil_contributions(pair, c, 0.0), "p"), total(foil_contributions(singles, c, 0.0), "s"), 1e-13);
  }
}

// A symmetric pair in head seas cannot excite sway, roll or yaw, nor couple them to heave.
TEST(MirroredPair, HeadSeasExciteOnlyTheSymmetricModes) {
  FoilElement e = horizontal(4.0, 2.0, -1.5, 2.5, 0.7);
  e.dihedral = 20.0 * kPi / 180.0;
  e.mirrored = true;
  FoilSystem sys;
  sys.elements = {e};
  for (double speed : {0.0, 3.0}) {
    FoilConditions c = conditions(1.2, 180.0);
    c.speed = speed;
    const auto t = total(foil_contributions(sys, c, 0.0), "t");
    for (int j : {1, 3, 5}) {
      EXPECT_LT(std::abs(t.force(j)), 1e-12 * max_abs(t.force)) << j;
      for (int k : {0, 2, 4}) EXPECT_LT(std::abs(t.added_mass(j, k)), 1e-12 * max_abs(t.added_mass)) << j << k;
    }
  }
}

TEST(Retracted, ContributesExactlyZero) {
  FoilSystem sys;
  sys.elements.push_back(horizontal(0.0, 0.0, -2.0));
  sys.volume = 2.0;
  sys.z_b = -2.0;
  sys.deployed = false;
  EXPECT_TRUE(foil_contributions(sys, conditions(1.0, 90.0), -1.0).empty());
  const core::ForceContribution t = total(foil_contributions(sys, conditions(1.0, 90.0), -1.0), "none");
  EXPECT_EQ(max_abs(t.added_mass) + max_abs(t.damping) + max_abs(t.stiffness) + max_abs(t.force), 0.0);
  EXPECT_EQ(max_abs(foil_hydrostatics(sys, kRho, kG, -1.0).stiffness), 0.0);
}

// One element given in the report's axes (x aft, y starboard; 5 m aft of G, 3 m to starboard,
// dihedral 30 deg from the report's +y, i.e. tip up and outboard) and the same element written in
// ours by hand: x = -5, y = -3, and its span direction (0, -cos 30, sin 30) = dihedral 150 deg.
TEST(ReportAxes, OneElementInBothConventions) {
  ReportElement r;
  r.span = 2.0;
  r.chord = 0.5;
  r.x_aft = 5.0;
  r.y_starboard = 3.0;
  r.z = -1.5;
  r.dihedral = 30.0 * kPi / 180.0;
  FoilElement from_report = from_report_axes(r);
  FoilElement ours;
  ours.span = 2.0;
  ours.chord = 0.5;
  ours.x = -5.0;
  ours.y = -3.0;
  ours.z = -1.5;
  ours.dihedral = 150.0 * kPi / 180.0;
  core::Vector6cd eta;
  eta << 0.0, cd(0.1, 0.05), cd(0.2, 0.0), cd(0.02, -0.01), cd(0.01, 0.0), cd(0.0, 0.005);
  for (double speed : {0.0, 2.0}) {
    FoilConditions c = conditions(1.1, 150.0, eta);
    c.speed = speed;
    if (speed == 0.0)
      expect_same(element_zero_speed(from_report, c), element_zero_speed(ours, c), 1e-14);
    else
      expect_same(element_forward_speed(from_report, c), element_forward_speed(ours, c), 1e-14);
  }
  // Physics of the signs: the element is aft (x < 0), so bow-down pitch lifts it: a heave force
  // from pitch acceleration, A35 = -x Q1 cos^2(G) > 0; it is to starboard (y < 0), so starboard-down
  // roll lowers it: A34 = y Q1 cos^2 G ... < 0 (through the normal's roll arm).
  const core::Matrix6d a = element_added_mass(from_report, kRho);
  const double q1 = kRho * kPi * 0.25 / 4.0 * 2.0, c2 = std::pow(std::cos(30.0 * kPi / 180.0), 2);
  EXPECT_NEAR(a(2, 4), 5.0 * q1 * c2, 1e-12 * q1);
  EXPECT_LT(a(2, 3), 0.0);
}

// Forward speed, horizontal element, heave: the circulatory lift -Q N.eta' with
// Q = rho U b C_L,alpha C(k1) gives B33 = s Re Q and K33 = -omega s Im Q (report FOIL B33), and in
// the quasi-steady limit the pitch stiffness is the steady lift slope (rho U^2 / 2) S C_L,alpha.
TEST(ForwardSpeed, HeaveDampingIsTheodorsenLift) {
  const FoilElement e = horizontal(0.0, 0.0, -2.0, 4.0, 1.0);
  FoilConditions c = conditions(1.0, 90.0);
  c.speed = 3.0;
  const core::ForceContribution f = element_forward_speed(e, c);
  const double w = std::abs(c.encounter()), b = 0.5, s = 4.0;
  const cd q = kRho * c.speed * b * 2.0 * kPi * theodorsen(w * b / c.speed);
  EXPECT_NEAR(f.damping(2, 2), s * q.real(), 1e-12 * s * std::abs(q));
  EXPECT_NEAR(f.stiffness(2, 2), -w * s * q.imag(), 1e-12 * s * std::abs(q) * w);
  c.omega = 1e-5;
  const core::ForceContribution steady = element_forward_speed(e, c);
  const double lift = 0.5 * kRho * 9.0 * s * 1.0 * 2.0 * kPi;
  EXPECT_NEAR(steady.stiffness(2, 4), lift, 1e-3 * lift);
  // Bow down (eta5 > 0) lowers the leading edge: the lift falls, F3 = -K35 eta5 < 0.
  EXPECT_GT(steady.stiffness(2, 4), 0.0);
}

// As U -> 0 the generalised Sears excitation keeps only its apparent-mass part, pi rho b^2 times the
// wave's acceleration following the foil, i omega_e w, averaged over the chord by
// (J0 + J2)(k3) = 2 J1(k3) / k3: the zero-speed inertial force with chordwise variation. Horizontal
// centreline element in head seas: w0 = i omega e^{kZ}, k3 = k b.
TEST(ForwardSpeed, ExcitationTendsToApparentMassForceAsSpeedVanishes) {
  const FoilElement e = horizontal(0.0, 0.0, -2.0, 4.0, 1.0);
  FoilConditions c = conditions(1.2, 180.0);
  c.speed = 1e-7;
  const core::ForceContribution f = element_forward_speed(e, c);
  const double k = 1.44 / kG, b = 0.5, we = c.encounter();
  const cd expected = kRho * kPi * b * b * 4.0 * cd(0.0, we) * cd(0.0, 1.2 * std::exp(-2.0 * k)) *
                      (2.0 * std::cyl_bessel_j(1.0, k * b) / (k * b));
  // 1e-6: the chordwise factor differs from ZERO's 1 by 7e-4 here, the circulatory part is O(U).
  EXPECT_NEAR(std::abs(f.force(2) - expected), 0.0, 1e-6 * std::abs(expected));
}

TEST(StrutWaveCoefficient, ReportTable) {
  EXPECT_EQ(strut_wave_coefficient(0.0), 0.0);
  EXPECT_NEAR(strut_wave_coefficient(0.35), 0.5 * (0.31 + 0.60), 1e-15);
  EXPECT_NEAR(strut_wave_coefficient(0.7), 1.25, 1e-15);
  EXPECT_NEAR(strut_wave_coefficient(1.0), 1.07, 1e-15);
  EXPECT_NEAR(strut_wave_coefficient(2.0), 0.535, 1e-15);
}

TEST(HoernerDrag, ReportValues) {
  EXPECT_NEAR(hoerner_drag(10.0 * kPi / 180.0), 0.467, 1e-12);
  EXPECT_EQ(hoerner_drag(45.0 * kPi / 180.0), 1.17);
  EXPECT_NEAR(hoerner_drag(170.0 * kPi / 180.0), 0.467, 1e-12);  // folded: 180 - 170 = 10 deg
}

TEST(Validation, RejectsBadElements) {
  FoilElement e = horizontal(0.0, 0.0, -2.0);
  EXPECT_NO_THROW(e.validate("case.toml:3"));
  FoilElement bad = e;
  bad.dihedral = 3.5;
  EXPECT_THROW(bad.validate("case.toml:3"), core::InputError);
  bad = e;
  bad.chord = 0.0;
  EXPECT_THROW(bad.validate("x"), core::InputError);
  bad = e;
  bad.dihedral = kPi / 2;
  bad.z = -1.0;  // vertical, span 4: reaches z = +1 without the surface-piercing flag
  EXPECT_THROW(bad.validate("x"), core::InputError);
  bad.surface_piercing = true;
  bad.z = -2.0;  // top end at the waterline: the immersed part of a strut
  EXPECT_NO_THROW(bad.validate("x"));
  bad = e;
  bad.mirrored = true;  // on the centreplane
  EXPECT_THROW(bad.validate("x"), core::InputError);
  try {
    FoilElement d = e;
    d.name = "elements[2]";
    d.span = -1.0;
    d.validate("case.toml:7");
    FAIL();
  } catch (const core::InputError& err) {
    EXPECT_EQ(err.field(), "elements[2].span");
    EXPECT_EQ(err.where(), "case.toml:7");
  }
}

}  // namespace
}  // namespace seakeep::foils
