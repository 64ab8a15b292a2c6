// Closed-form hydrostatics of Journee's general Wigley form, shared by the hullgen tests.
#pragma once

#include <cmath>
#include <vector>

#include "seakeep/hullgen/parametric.hpp"

namespace seakeep::hullgen::test {

// Closed-form Wigley integrals. With xi = 2x/L and zeta = depth below the waterline over T:
//   int_{-1}^{1} (1 - xi^2)(1 + a2 xi^2) dxi = 4/3 + 4 a2 / 15,   int (1 - xi^2)^4 dxi = 256/315,
//   int_0^1 (1 - zeta^2) dzeta = 2/3,  int_0^1 zeta^2 (1 - zeta^8) dzeta = 8/33,
//   first moments in zeta: int_0^1 zeta (1 - zeta^2) = 1/4, int_0^1 zeta^3 (1 - zeta^8) = 1/4 - 1/12 = 1/6.
struct WigleyExact {
  double volume, kb, awp, it, il;
};

// int_{-1}^{1} of a polynomial in xi given by coefficients c[k] xi^k.
inline double poly_integral(const std::vector<double>& c) {
  double s = 0.0;
  for (std::size_t k = 0; k < c.size(); k += 2) s += 2.0 * c[k] / (k + 1.0);
  return s;
}
inline std::vector<double> poly_mul(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

inline WigleyExact wigley_exact(const WigleyParameters& p) {
  const double l = p.length, b = p.beam, t = p.draft;
  const std::vector<double> s1{1.0, 0.0, -1.0}, s2{1.0, 0.0, p.a2};
  const std::vector<double> f = poly_mul(s1, s2);                                      // waterline shape
  const std::vector<double> s4 = poly_mul(poly_mul(s1, s1), poly_mul(s1, s1));         // (1 - xi^2)^4
  const double fx = poly_integral(f), gx = poly_integral(s4);
  WigleyExact e{};
  // V = int int 2y dz dx = B (L/2) T [ (2/3) fx + alpha (8/33) gx ]
  e.volume = b * 0.5 * l * t * (2.0 / 3.0 * fx + p.alpha * 8.0 / 33.0 * gx);
  // depth of the centroid below the waterline: B (L/2) T^2 [ (1/4) fx + alpha (1/6) gx ] / V
  const double depth = b * 0.5 * l * t * t * (0.25 * fx + p.alpha / 6.0 * gx) / e.volume;
  e.kb = t - depth;
  e.awp = b * 0.5 * l * fx;
  // I_T = int (2/3) y^3 dx = (2/3) (B/2)^3 (L/2) int f^3;  I_L = int 2 y x^2 dx = B (L/2)^3 int xi^2 f
  e.it = 2.0 / 3.0 * std::pow(0.5 * b, 3) * 0.5 * l * poly_integral(poly_mul(f, poly_mul(f, f)));
  e.il = b * std::pow(0.5 * l, 3) * poly_integral(poly_mul(f, {0.0, 0.0, 1.0}));
  return e;
}

}  // namespace seakeep::hullgen::test
