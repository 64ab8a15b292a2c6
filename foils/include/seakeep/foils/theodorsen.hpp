// Unsteady thin-aerofoil functions for the forward-speed foil terms (report subroutines THEO and
// EXCIT; Theodorsen 1935, NACA Report 496; Sears 1941). Time factor e^{+i omega t}, reduced
// frequency on the semi-chord b = c / 2.
#pragma once

#include <complex>

namespace seakeep::foils {

// Theodorsen's lift-deficiency function C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n the
// Hankel functions of the second kind, from Boost.Math cyl_bessel_j / cyl_neumann. C(0) = 1,
// C(k) -> 1/2 as k -> infinity; C(-k) = conj C(k). Accuracy: a few 1e-16 (Boost's Bessel).
std::complex<double> theodorsen(double k);

// Lift and moment of a flat plate at speed U in an upwash w0 e^{i(omega t - kappa xi)} (xi aft
// of mid-chord), per 2 pi rho U b w0 (lift) and pi rho U b^2 w0 (moment about mid-chord, nose up),
// with k1 = omega b / U and k3 = kappa b (report EXCIT, EXL and EXM; J_n of k3):
//   lift   = lambda C(k1) (J0 - i J1) + i (k1 / 2) (J0 + J2)
//   moment = lambda C(k1) (J0 - i J1) + i J1 + J2 - (k1 / 4) (J1 + J3)
// lambda = lift slope / (2 pi) scales the circulatory part. For a frozen gust (k3 = k1) the lift
// is Sears' function and acts at the quarter chord (moment = lift); for k3 = 0 it is Theodorsen's
// plunging plate, lift C + i k1/2, moment C.
struct GustFactors {
  std::complex<double> lift, moment;
};
GustFactors gust_factors(double k1, double k3, double lambda = 1.0);

}  // namespace seakeep::foils
