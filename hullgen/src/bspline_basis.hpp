// Cubic B-spline basis on [0, 1] with uniform interior knots and clamped ends (de Boor, A
// Practical Guide to Splines, 2001, ch. IX: Cox-de Boor recursion; derivatives by his (X.11)).
#pragma once

#include <vector>

namespace seakeep::hullgen::detail {

class BsplineBasis {
 public:
  static constexpr int kDegree = 3;
  explicit BsplineBasis(int intervals);

  int size() const { return intervals_ + kDegree; }  // number of basis functions
  int intervals() const { return intervals_; }
  // The knot span holding u (u clamped to [0, 1]); the nonzero functions are span .. span + 3.
  int span(double u) const;
  // Values (derivative = 0), first or second derivatives of the 4 functions nonzero at u,
  // B_{span+k}, k = 0..3.
  void evaluate(double u, int derivative, double out[4]) const;
  // Gram matrix of the given derivative, G_ij = int_0^1 B_i^(d) B_j^(d) du (dense, size() x size()),
  // by 4-point Gauss-Legendre on each span (exact for the degree-6 products).
  std::vector<std::vector<double>> gram(int derivative) const;

 private:
  double basis(int i, int p, double u, int derivative) const;
  int intervals_;
  std::vector<double> knots_;
};

}  // namespace seakeep::hullgen::detail
