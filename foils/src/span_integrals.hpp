// Closed-form integrals over an element's span, y' in [-s/2, s/2] (report eqs. 21, 29-30).
#pragma once

#include <complex>

namespace seakeep::foils::detail {

struct SpanMoments {
  std::complex<double> m0, m1;  // int e^{G y'} dy', int y' e^{G y'} dy'
};
// 2 sinh(G s/2) / G and (s cosh(G s/2) - 2 sinh(G s/2) / G) / G; Taylor series for |G s| < 1
// (30 terms, the remainder below 1e-40 relative), so G = 0 (a horizontal element in beam-on
// following seas) is exact.
SpanMoments exp_moments(std::complex<double> g, double span);

struct AbsMoments {
  double m0 = 0, m1 = 0, m2 = 0;  // int |A + B y'| y'^n dy', n = 0, 1, 2
};
// |A + B y'| = |B| sqrt((y' - y0)^2 + d^2), y0 = -Re(A B*)/|B|^2, d = |Im(A B*)|/|B|^2: the
// antiderivatives of sqrt(u^2 + d^2) u^n in closed form (asinh). When |B| s/2 < 1e-4 |A| the
// second-order Taylor expansion about y' = 0 is used instead (the report's eq. 26 carried one
// order further), which avoids the cancellation of the closed form there.
AbsMoments abs_linear_moments(std::complex<double> a, std::complex<double> b, double span);

}  // namespace seakeep::foils::detail
