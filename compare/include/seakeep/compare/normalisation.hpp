// Frequency variables, response quantities and their normalisations for comparing transfer
// functions with model tests (docs/compare.md). Every value is converted through one canonical,
// scale-free form (Froude scaling leaves it unchanged):
//   x:            omega sqrt(L/g) of the wave (not encounter) frequency, deep water k = omega^2/g;
//   motions:      translations eta/zeta_a, rotations eta L/zeta_a;
//   added mass:   A_ij/(rho V L^p), damping B_ij/(rho V L^p) sqrt(L/g), p = rotational indices of ij;
//   excitation:   |X_i|/(rho g L^(2+r)) per unit wave amplitude, r = 1 for moments;
//   points:       motions eta/zeta_a, accelerations a L/(g zeta_a);
//   phase:        lead in degrees relative to the wave crest at O (docs/conventions.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "seakeep/core/constants.hpp"

namespace seakeep::compare {

// The abscissa of a measured curve (header name in brackets).
enum class XKind {
  Omega,       // omega [rad/s], wave frequency
  OmegaE,      // omega_e [rad/s], encounter frequency
  Period,      // period [s], wave period 2 pi/omega
  LambdaOverL, // lambda_over_L [-], wave length over model length
  OmegaNd,     // omega_sqrt_L_over_g [-]
  OmegaENd,    // omega_e_sqrt_L_over_g [-] (Journee's omega')
};
std::optional<XKind> parse_x_kind(std::string_view lower_case_name);
std::string x_name(XKind kind);
std::string x_label(XKind kind);  // axis label with units

// Main dimensions of one model (model or full scale); zero means not known.
struct ModelDimensions {
  double length = 0.0;  // m, the L of every nondimensional form
  double g = core::kGravity;
  double rho = 0.0;     // kg/m^3
  double volume = 0.0;  // m^3, displaced volume
  double c33 = 0.0;     // N/m, heave restoring
  double c55 = 0.0;     // N m/rad, pitch restoring
  // Froude scaling by lambda = L_new / L (same fluid): V lambda^3, C33 lambda^2, C55 lambda^4.
  ModelDimensions froude_scaled(double lambda) const;
};

// Deep-water wave met at speed U [m/s] on heading mu [rad]: omega_e = omega - k U cos mu.
struct WavePoint {
  double omega = 0.0, omega_e = 0.0, k = 0.0;
};
WavePoint wave_point(double omega, double speed, double heading, double g);

// Wave frequency omega [rad/s] of abscissa x; throws InputError(where, field) when x is not
// positive or when an encounter frequency in following seas belongs to more than one wave.
double omega_from_x(XKind kind, double x, const ModelDimensions& dims, double speed, double heading,
                    const std::string& where, const std::string& field);
double x_from_omega(XKind kind, double omega, const ModelDimensions& dims, double speed, double heading);

enum class Family { Motion, AddedMass, Damping, Excitation, Point };
// A response quantity: motion mode i, coefficient ij, or exciting force/moment i (modes 1-6:
// surge, sway, heave, roll, pitch, yaw); or local quantity j (point_quantities()) at point i of
// the case's [output] points (points.csv of seakeep rao).
struct Quantity {
  Family family = Family::Motion;
  int i = 3, j = 3;
  std::string name() const;  // heave, a33, b35, x5, vertical_acceleration@2
  bool operator==(const Quantity&) const = default;
};
std::optional<Quantity> parse_quantity(std::string_view lower_case_name);
// The local quantities of points.csv: motions (m/m) first, then accelerations (m/s^2 per m).
const std::vector<std::string>& point_quantities();
inline constexpr int kFirstPointAcceleration = 4;

// Amplitude normalisations (header tokens in docs/compare.md).
enum class Norm {
  MPerM,             // m/m: translation per wave amplitude
  RadPerM,           // rad/m
  DegPerM,           // deg/m
  PerKZeta,          // per_k_zeta: rotation / (k zeta_a), per wave slope
  Per2PiZetaOverL,   // per_2pi_zeta_over_L: rotation / (2 pi zeta_a / L) (Journee 1992)
  Si,                // si: kg, kg m, kg m^2; N s/m ...; N/m, N m/m
  NdRhoV,            // nd_rho_V: A/(rho V L^p); B/(rho V L^p) sqrt(L/g) (Journee 1992)
  NdRhoL,            // nd_rho_L: A/(rho L^(3+p)); B/(rho omega_e L^(3+p)) (WAMIT, ULEN = L)
  PerC,              // per_C: |X3|/(C33 zeta_a), |X5|/(k C55 zeta_a) (Journee 1992)
  NdRhoGL,           // nd_rho_g_L: |X|/(rho g L^(2+r) zeta_a) (WAMIT, ULEN = L)
  MPerS2PerM,        // m/s^2/m: acceleration per wave amplitude
  GPerM,             // g/m: acceleration in units of g per wave amplitude
};
std::string norm_token(Norm norm);
std::vector<Norm> allowed_norms(const Quantity& q);
std::optional<Norm> parse_norm(std::string_view lower_case_token, const Quantity& q);
std::string value_label(const Quantity& q, Norm norm);  // axis label with units

// A point where a value is converted: the model's dimensions and the wave met there.
struct PointContext {
  ModelDimensions dims;
  WavePoint wave;
};
// value in `norm` -> canonical form, and back. Throws InputError(where, "norm") when a dimension
// the normalisation needs (rho, volume, C33, C55) is not known.
double to_canonical(const Quantity& q, Norm norm, double value, const PointContext& at, const std::string& where = {});
double from_canonical(const Quantity& q, Norm norm, double canonical, const PointContext& at,
                      const std::string& where = {});
std::string canonical_name(const Quantity& q);

// Phases: lead or lag, degrees or radians, always relative to the wave crest at O.
enum class PhaseNorm { DegLead, DegLag, RadLead, RadLag };
std::optional<PhaseNorm> parse_phase_norm(std::string_view lower_case_token);
std::string phase_token(PhaseNorm norm);
double phase_to_lead_deg(PhaseNorm norm, double value);
double phase_from_lead_deg(PhaseNorm norm, double lead_deg);
// Angle in degrees wrapped to (-180, 180].
double wrap_deg(double deg);

}  // namespace seakeep::compare
