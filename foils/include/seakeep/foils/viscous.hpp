// Empirical pieces of the zero-speed foil model (report eqs. 22, 31; subroutine ZERO).
#pragma once

#include <array>

namespace seakeep::foils {

// Drag coefficient of a flat plate at angle of attack alpha [rad] to the flow (report, after
// Hoerner 1958): 0.0467 alpha[deg] below 40 deg, 1.17 from 40 deg (the report's values, with
// their jump from 1.87 to 1.17 at 40 deg kept as published). alpha is folded into [0, 90] deg.
double hoerner_drag(double alpha);

// Equivalent linearisation of a quadratic force b1 |v| v for v = V cos(omega t) (report eq. 11b):
// the linear coefficient (8 / (3 pi)) b1 V dissipates the same energy per cycle.
inline constexpr double kEquivalentLinear = 8.0 / (3.0 * 3.14159265358979323846);

// The report's strut wave-making coefficient C_w(nu s), nu s = omega^2 s / g (ZERO's CWPTS at
// nu s = 0, 0.1, ..., 1.0, read from Frank close-fit results, its Fig. 4; linear between the
// points, 1.07 / (nu s) beyond 1). The strut's sway damping is (pi / 2) rho omega C_w c s^2.
inline constexpr std::array<double, 11> kReportCw{0.0, 0.24, 0.11, 0.31, 0.60, 0.90, 1.13, 1.25, 1.23, 1.15, 1.07};
double strut_wave_coefficient(double nu_s);

}  // namespace seakeep::foils
