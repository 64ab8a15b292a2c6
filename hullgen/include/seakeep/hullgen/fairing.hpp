// Fairing of noisy or sparse offsets: a least-squares tensor-product cubic B-spline surface
// y(x, z) (half-breadth over station and height) with a roughness penalty (a penalised
// regression spline, Eilers & Marx 1996, Stat. Sci. 11(2); here with the exact thin-plate
// roughness of the spline, Wahba 1990 ch. 2):
//   minimise  sum_i (y(x_i, z_i) - y_i)^2 + N lambda  int int (y_uu^2 + 2 y_uv^2 + y_vv^2) du dv
// in normalised coordinates u = (x - x_aft) / (x_fore - x_aft), v = z / depth, so that lambda is
// nondimensional. The normal equations are solved by sparse Cholesky (SuiteSparse CHOLMOD).
// The faired hull is evaluated at the requested stations from the keel (interpolated between
// the input stations' keels) to the deck, negative half-breadths clipped to 0.
#pragma once

#include "seakeep/hullgen/hull.hpp"

namespace seakeep::hullgen {

struct FairingOptions {
  int stations = 0;          // output stations; 0: the input stations' x positions
  int points = 41;           // output points per station, keel to deck (cosine spaced)
  double smoothing = 1e-8;   // lambda, nondimensional roughness weight
  int intervals_x = 0;       // B-spline knot intervals along x; 0: (stations - 1) / 4 within 4..40
  int intervals_z = 0;       // along z; 0: (most points per station - 1) / 4 within 3..20
  void validate() const;
};

struct FairingResult {
  Hull hull;                  // the faired offsets
  double rms_residual = 0.0;  // root mean square of (fit - data) over the input points [m]
  double max_residual = 0.0;  // largest |fit - data| [m]
  int data_points = 0;        // input points fitted
  int coefficients = 0;       // B-spline coefficients solved for
};

// Throws InputError for hulls it cannot represent as y(x, z): chine points (a fair surface would
// round the knuckle), or horizontal runs other than a flat keel or a flat deck.
FairingResult fair_hull(const Hull& hull, const FairingOptions& options);

}  // namespace seakeep::hullgen
