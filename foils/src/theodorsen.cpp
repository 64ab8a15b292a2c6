#include "seakeep/foils/theodorsen.hpp"

#include <cmath>

#include <boost/math/special_functions/bessel.hpp>

namespace seakeep::foils {

using cd = std::complex<double>;

cd theodorsen(double k) {
  if (k == 0.0) return 1.0;
  if (k < 0.0) return std::conj(theodorsen(-k));
  if (std::isinf(k)) return 0.5;
  namespace bm = boost::math;
  const double j0 = bm::cyl_bessel_j(0, k), j1 = bm::cyl_bessel_j(1, k);
  const double y0 = bm::cyl_neumann(0, k), y1 = bm::cyl_neumann(1, k);
  const cd h0(j0, -y0), h1(j1, -y1);
  return h1 / (h1 + cd(0.0, 1.0) * h0);
}

GustFactors gust_factors(double k1, double k3, double lambda) {
  namespace bm = boost::math;
  // J_n(-x) = (-1)^n J_n(x): the odd orders change sign with the direction of the wave.
  const double a = std::abs(k3), sign = k3 < 0.0 ? -1.0 : 1.0;
  const double j0 = bm::cyl_bessel_j(0, a), j1 = sign * bm::cyl_bessel_j(1, a), j2 = bm::cyl_bessel_j(2, a),
               j3 = sign * bm::cyl_bessel_j(3, a);
  const cd circulatory = lambda * theodorsen(k1) * cd(j0, -j1);
  return {circulatory + cd(0.0, 0.5 * k1 * (j0 + j2)), circulatory + cd(j2 - 0.25 * k1 * (j1 + j3), j1)};
}

}  // namespace seakeep::foils
