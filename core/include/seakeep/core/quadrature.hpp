// Quadrature of sampled data.
#pragma once

#include <vector>

namespace seakeep::core {

// integral of f over [x.front(), x.back()] from samples at increasing, possibly unequal, nodes:
// composite Simpson on unequal pairs of intervals (exact for quadratics), the last interval of an
// odd count by the quadratic through the last three nodes; two nodes: the trapezoid.
double integrate_samples(const std::vector<double>& x, const std::vector<double>& f);

}  // namespace seakeep::core
