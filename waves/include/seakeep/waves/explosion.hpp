// Explosion-generated waves (docs/theory/waves.md; seed 000 = Tetra Tech / ONR N00014-76-C-0261,
// sections 4.2-4.3, eqs. 51-59, after Kajiura 1963 and Le Mehaute 1971). SI in and out; the
// empirical correlations are applied in their own units (lengths in ft, W in lb of TNT, 1 kt = 2e6
// lb) and converted here, once.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "seakeep/core/constants.hpp"
#include "seakeep/waves/transfer_function.hpp"

namespace seakeep::waves {

inline constexpr double kFoot = 0.3048;               // m
inline constexpr double kPoundsPerKiloton = 2.0e6;    // lb TNT per kt (seed 000, section 7.2)
// First maximum of J3: J3'(x) = 0 at x = 4.20119 (seed 000 eq. 53 rounds it to 4.2), J3 = 0.434394.
double j3_first_maximum_argument();
double j3_first_maximum_value();

// Initial parabolic crater eta(r, 0) = eta0 [2 (r/R0)^2 - 1] for r < R0, 0 outside (eq. 51).
struct Crater {
  double radius = 0.0;  // R0 [m]
  double height = 0.0;  // eta0 [m]
};

enum class DepthRegime { Deep, Intermediate, Shallow };
const char* to_string(DepthRegime r);

struct ExplosionInput {
  double yield_kt = 0.0;                                    // kt TNT
  double water_depth = std::numeric_limits<double>::infinity();  // d [m]
  std::optional<double> burst_depth;                       // Z [m], negative below the surface
  // eta_max r / W^0.54 [ft^2 / lb^0.54] (seed Fig. 4). 10 is seed 000's conservative average for a
  // charge at the upper critical depth Z / W^0.3 = -0.05 (measured values reach ~18).
  double eta_r_coefficient = 10.0;
  // k_max W^0.3 [lb^0.3 / ft] (eq. 55). Unset: 0.44 if burst_depth gives 0 > Z/W^0.3 > -0.25,
  // 0.39 if -0.25 >= Z/W^0.3 > -7.5, and 0.39 when no burst depth is given (the value that
  // reproduces seed 000 Tables 6-7; its text's "0.29" is a misprint).
  std::optional<double> kmax_coefficient;
  bool allow_extrapolation = false;  // turn refusals outside the correlations' ranges into warnings
  double g = core::kGravity;
  void validate() const;
};

struct ExplosionSource {
  ExplosionInput input;
  double yield_lb = 0.0;
  DepthRegime regime = DepthRegime::Deep;
  double depth_over_w03 = std::numeric_limits<double>::infinity();   // d / W^0.3 [ft / lb^0.3]
  double depth_over_w13 = std::numeric_limits<double>::infinity();   // d / W^(1/3)
  double kmax_coefficient = 0.39;  // used
  double kmax = 0.0;               // k_max [rad/m] (deep and intermediate)
  Crater crater;                   // deep and intermediate (eqs. 53-54)
  double depth_factor = 1.0;       // eq. 56 factor on the deep-water elevation
  double eta_max_r = 0.0;          // eta_max r [m^2] (deep and intermediate)
  double beta = 1.0;               // eq. 59 (shallow)
  std::vector<std::string> warnings;
};

// Source parameters from yield and depths; InputError outside the correlations' ranges unless
// allow_extrapolation (then a warning is recorded).
ExplosionSource explosion_source(const ExplosionInput& input);

struct MaximumWave {
  double range = 0.0;           // r [m]
  double amplitude = 0.0;       // eta_max [m]
  double height = 0.0;          // 2 eta_max (deep/intermediate); eta_max for the shallow solitary wave
  double period = 0.0;          // 2 pi / omega(k_max) [s]; NaN for the shallow (solitary) regime
  double celerity = 0.0;        // omega / k [m/s]; solitary c = sqrt(g d)(1 + h/2d) in shallow water
  double wavenumber = 0.0;      // k_max [rad/m]
  double group_velocity = 0.0;  // [m/s]
  double arrival_time = 0.0;    // r / c_g [s] (deep/intermediate); r / c (shallow)
  double range_over_radius = 0.0;  // r / R0
  std::vector<std::string> warnings;
};

// The maximum wave of the leading envelope at range r: eta_max = f_d (eta_max r)/r with
// k = k_max (deep: eqs. 53-55; intermediate: times eq. 56), or the WES shallow-water correlation
// eta_max r^beta / W^(beta/3 + 0.25) = 1.44 (d/W^(1/3))^0.93, beta = 0.83 (d/W^(1/3))^0.07
// (eqs. 58-59; lengths in ft; the exponent placement is our reading of the OCR).
MaximumWave maximum_wave(const ExplosionSource& source, double range);

// Stationary-phase far field (eq. 52 with its square root restored and the sign of the exact
// integral): eta = -(eta0 R0 / r) sqrt[(V/k) / (-dV/dk)] J3(k R0) cos(k r - omega t), k the root of
// V(k) = r/t; 0 ahead of the fastest waves (r/t >= sqrt(g d)). Any depth. Seed 000's formula, kept
// as such: its packet peak is within 0.3 % of the exact one for r/R0 >= 10, but pointwise it is
// 25 %, 17 %, 13 % and 6 % of the peak off at r/R0 = 10, 15, 20, 40 (docs/waves.md).
double far_field_elevation(const Crater& crater, double r, double t,
                           double depth = std::numeric_limits<double>::infinity(), double g = core::kGravity);
// Second-order stationary phase with the source spectrum split into its two crater-rim waves:
// J3(kR0) J0(kr) = sum_s (1/4) Re{B_s e^{i k (r + s R0)}} + non-stationary terms, B_s =
// H0^(1)(kr) e^{-ikr} H3^(s)(kR0) e^{-iskR0} (s = +-1, H^(+1) = H^(1), H^(-1) = H^(2)), slowly varying;
// each rim term by the next order of the expansion of integral B exp(i psi) dk about its
// stationary point cg = (r + s R0)/t (Bleistein & Handelsman 1975, eq. 6.1.27 form:
// B0 + (i/psi2)(B2/2 - B1 psi3/(2 psi2) - B0 psi4/(8 psi2) + 5 B0 psi3^2/(24 psi2^2))); B
// derivatives from the Chebyshev fit below. eq. 52 treats J3(kR0) as the slowly varying amplitude
// although it oscillates on the same k scale as the phase; its pointwise error is O(k R0^2 / r)
// (docs/waves.md). 0 for r <= R0.
double far_field_elevation_second_order(const Crater& crater, double r, double t,
                                        double depth = std::numeric_limits<double>::infinity(),
                                        double g = core::kGravity);
// The rim-wave stationary phase above carried to `corrections` terms beyond the leading one
// (0..4; 1 = far_field_elevation_second_order), every term from the general one-dimensional
// expansion (Hormander 1983, Thm 7.7.5), the Taylor coefficients of B_s and of the phase by
// Chebyshev interpolation on [k0/2, 3k0/2]. Accurate once k R0 >~ 3 at the stationary points
// (the main packet and after); it fails for the leading long waves, where H3(kR0) is singular-like.
double far_field_elevation_rim_waves(const Crater& crater, double r, double t,
                                     double depth = std::numeric_limits<double>::infinity(),
                                     double g = core::kGravity, int corrections = 3);
// The far field to use: at each (r, t) the rim-wave expansion above or the single wave
// (1/2) Re{J3(kR0) H0^(1)(kr) e^{-i omega t}} about c_g = r/t (J3 slowly varying: the leading long
// waves), both to `corrections` terms, whichever has the smaller last term. Default 3 corrections:
// pointwise within 0.26 % of the packet peak at r/R0 = 10 and 0.003 % at 20 in deep water (table in
// docs/waves.md); eq. 52 (far_field_elevation) is 25 % off at r/R0 = 10.
inline constexpr int kFarFieldCorrections = 3;
double far_field_elevation_asymptotic(const Crater& crater, double r, double t,
                                      double depth = std::numeric_limits<double>::infinity(),
                                      double g = core::kGravity, int corrections = kFarFieldCorrections);
// Local wave of the far field at (r, t): the frequency component met there.
struct LocalWave {
  bool exists = false;
  double wavenumber = 0.0, omega = 0.0;  // rad/m, rad/s
  double amplitude = 0.0;                // signed envelope -(eta0 R0/r) sqrt(...) J3(k R0) [m]
  double phase = 0.0;                    // k r - omega t [rad]
};
LocalWave far_field_local_wave(const Crater& crater, double r, double t,
                               double depth = std::numeric_limits<double>::infinity(), double g = core::kGravity);

// Exact linear Cauchy-Poisson solution for the crater (Kajiura 1963; docs/theory/waves.md):
// eta(r, t) = -eta0 R0 integral_0^inf J3(k R0) J0(k r) cos(omega(k) t) dk, omega^2 = g k tanh(k d).
// Gauss-Legendre panels no longer than half the local oscillation up to K, plus the
// integration-by-parts tail of the Bessel asymptotic forms beyond K (error well below 1e-4 of the
// crater height for r != R0; tested against the initial condition at t = 0).
double exact_elevation(const Crater& crater, double r, double t,
                       double depth = std::numeric_limits<double>::infinity(), double g = core::kGravity);

// The same exact field at one range r for the times t_n = n dt, n = 0 .. count-1, all at once
// (docs/theory/waves.md "Exact field at one range"): with k = k(omega) the integral becomes a
// cosine transform, eta(r, t) = -eta0 R0 integral_0^inf J3(k R0) J0(k r) cos(omega t) / c_g domega,
// summed by the trapezoidal rule on a uniform omega grid with one FFT. Frequencies above those
// that reach r by the last time (group velocity |r - R0| / t) are switched off by a C-infinity
// taper, and the grid's period is six times the record, so that the aliased copies of the record
// (Poisson summation) are negligible. O(count log count) against count calls of exact_elevation;
// within 1e-6 of the crater height of it (explosion_history_test). InputError for r <= 0, dt <= 0
// or a step too coarse for the waves that reach r.
std::vector<double> exact_elevation_history(const Crater& crater, double r, double dt, std::size_t count,
                                            double depth = std::numeric_limits<double>::infinity(),
                                            double g = core::kGravity);
// The highest frequency exact_elevation_history keeps at range r for a record of duration T [rad/s].
double history_cutoff_omega(const Crater& crater, double r, double duration,
                            double depth = std::numeric_limits<double>::infinity(), double g = core::kGravity);

// A craft moving from (x0, y0) relative to the burst (earth axes) at speed U with course angle
// `course` [rad] from the earth x axis: elevation at its origin and its linear responses, from
// the far field seen as a locally plane wave arriving radially (docs/theory/waves.md "Wave field
// seen by a moving craft"): r(t) = Re{H(omega, mu) A exp(i (k r - omega t))}, mu = angle from the
// craft's +x to the outward radial direction. Samples t_j = t0 + j dt.
struct CraftTrack {
  double x0 = 0.0, y0 = 0.0;  // m, position at t = 0 relative to the burst
  double speed = 0.0;         // m/s
  double course = 0.0;        // rad
};
struct ExplosionRecord {
  std::vector<double> time, elevation;
  std::vector<std::vector<double>> responses;  // responses[i][j]
};
ExplosionRecord explosion_record_at_craft(const Crater& crater, const CraftTrack& track,
                                          const std::vector<TransferFunction>& responses, double t0, double dt,
                                          std::size_t count,
                                          double depth = std::numeric_limits<double>::infinity(),
                                          double g = core::kGravity);

}  // namespace seakeep::waves
