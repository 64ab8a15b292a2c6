// Complex exponential integral E1(z), its scaled form e^z E1(z), and the
// free-surface wave term P(u) used by the 2-D (Frank close-fit) Green function.
//
// Branch conventions (principal branch, cut along the negative real axis):
//   * E1(z) is continuous from above onto the cut:  E1(-x + i0) = -Ei(x) - i*pi,
//     and from below:                                E1(-x - i0) = -Ei(x) + i*pi   (x > 0).
//   * The side of the cut is decided by std::signbit(z.imag()): an imaginary part
//     of +0.0 selects the +i0 side, -0.0 the -i0 side (the same rule as std::log).
//   * sgn(Im u) in P(u) follows the same rule: +1 for +0.0, -1 for -0.0.
//
// Special arguments: z == 0 throws std::domain_error (E1 has a logarithmic
// singularity there); a NaN or infinite component yields a quiet NaN result.
// E1 itself overflows to infinity for Re z below about -709 (the scaled form and
// P stay finite there), and P for Re u above about 709.
// A truncated series that cannot certify its own accuracy throws core::NumericalError
// (seakeep/core/error.hpp); that would indicate a defect in the region tables.
//
// Accuracy: relative error <= 1e-13 on the reference set
// tests/unit/core/data/expint_reference.csv (worst measured about 1e-14 on 1e5
// mpmath points, typically 1e-16) for all three functions. P(u) has zeros: the real
// u0 = -0.3725074107813666 (where -e^u Ei(-u) changes sign) and complex pairs near
// -3.0073 +- 5.9667i, -3.6878 +- 12.3538i, -4.0887 +- 18.6864i, ... (Re u ~ -ln(pi|u|),
// Im u ~ 2 pi k). The real zero and the first eight pairs (|Im u| < 51) are evaluated
// by Taylor series about the zero, so relative accuracy holds right up to them; near
// the further ones P is a difference of terms of size pi|e^u| and its error is about
// 1e-16 pi|e^u| in absolute terms.
#pragma once

#include <complex>

namespace seakeep::core {

// Exponential integral E1(z) = int_z^inf e^{-t}/t dt (A&S 5.1.1, DLMF 6.2.1).
std::complex<double> expint_e1(std::complex<double> z);

// Scaled exponential integral e^z E1(z); no overflow for large |z|.
std::complex<double> expint_e1_scaled(std::complex<double> z);

// Wave term P(u) = e^u [E1(u) + i*pi*sgn(Im u)] = -e^u Ei(-u).  P is analytic
// across the negative real axis (cut along the positive real axis instead); on
// Im u = 0, Re u < 0 it is real and equals -e^u Ei(-u).  It satisfies
// dP/du = P - 1/u.
std::complex<double> wave_term_p(std::complex<double> u);

}  // namespace seakeep::core
