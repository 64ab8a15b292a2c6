#include "span_integrals.hpp"

#include <cmath>

namespace seakeep::foils::detail {

using cd = std::complex<double>;

SpanMoments exp_moments(cd g, double span) {
  const double h = 0.5 * span;
  const cd z = g * h;
  if (std::abs(z) < 0.5) {
    // m0 = 2h sum z^{2n}/(2n+1)!, m1 = 2h^2 sum_{m odd} z^m / (m! (m+2)).
    cd m0 = 0.0, m1 = 0.0, term = 1.0;  // term = z^m / m!
    for (int m = 0; m < 30; ++m) {
      if (m % 2 == 0)
        m0 += term / static_cast<double>(m + 1);
      else
        m1 += term / static_cast<double>(m + 2);
      term *= z / static_cast<double>(m + 1);
    }
    return {2.0 * h * m0, 2.0 * h * h * m1};
  }
  const cd sh = std::sinh(z), ch = std::cosh(z);
  return {2.0 * sh / g, (span * ch - 2.0 * sh / g) / g};
}

namespace {
// d^2 asinh(u / d), zero in the limit d -> 0.
double d2_asinh(double u, double d) { return d > 0.0 ? d * d * std::asinh(u / d) : 0.0; }
double f0(double u, double d) { return 0.5 * (u * std::hypot(u, d) + d2_asinh(u, d)); }
double f1(double u, double d) {
  const double r = std::hypot(u, d);
  return r * r * r / 3.0;
}
double f2(double u, double d) {
  const double r = std::hypot(u, d);
  return 0.25 * u * r * r * r - 0.25 * d * d * f0(u, d);
}
}  // namespace

AbsMoments abs_linear_moments(cd a, cd b, double span) {
  const double h = 0.5 * span, ab = std::abs(b), aa = std::abs(a);
  AbsMoments m;
  if (ab * h < 1e-4 * aa || ab == 0.0) {
    // |A + B y| = |A| + c1 y + c2 y^2 + O(y^3), c1 = Re(A B*)/|A|, c2 = Im(A B*)^2 / (2 |A|^3).
    const cd p = a * std::conj(b);
    const double c1 = aa > 0.0 ? p.real() / aa : 0.0, c2 = aa > 0.0 ? 0.5 * p.imag() * p.imag() / (aa * aa * aa) : 0.0;
    const double h3 = 2.0 * h * h * h / 3.0, h5 = 2.0 * std::pow(h, 5) / 5.0;
    m.m0 = 2.0 * h * aa + c2 * h3;
    m.m1 = c1 * h3;
    m.m2 = aa * h3 + c2 * h5;
    return m;
  }
  const cd p = a * std::conj(b);
  const double y0 = -p.real() / (ab * ab), d = std::abs(p.imag()) / (ab * ab);
  const double u1 = -h - y0, u2 = h - y0;
  const double i0 = f0(u2, d) - f0(u1, d), i1 = f1(u2, d) - f1(u1, d), i2 = f2(u2, d) - f2(u1, d);
  m.m0 = ab * i0;
  m.m1 = ab * (i1 + y0 * i0);
  m.m2 = ab * (i2 + 2.0 * y0 * i1 + y0 * y0 * i0);
  return m;
}

}  // namespace seakeep::foils::detail
