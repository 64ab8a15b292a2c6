// Gauss-Legendre panels with a cheap a-posteriori error estimate (internal to acv_kernel).
// Nodes and weights come from boost::math::quadrature::gauss; the estimate is the size of the two
// highest discrete Legendre coefficients of the integrand on the panel, which bounds the
// polynomial-interpolation error and so (conservatively) the Gauss error.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace seakeep::acv_kernel::detail {

inline constexpr int kPanelPoints = 20;

struct GaussRule {
  std::array<double, kPanelPoints> x{};   // nodes on [-1, 1], ascending
  std::array<double, kPanelPoints> w{};   // weights
  std::array<double, kPanelPoints> e1{};  // (2m+1)/2 w_i P_m(x_i) for m = N-1
  std::array<double, kPanelPoints> e2{};  // same for m = N-2
};

const GaussRule& gauss_rule();

// A panel [a, b] of one integration variable.
struct Panel {
  double a;
  double b;
};

// Nodes of all panels (kPanelPoints per panel) and their weights scaled to the panel.
struct PanelNodes {
  std::vector<Panel> panels;
  std::vector<double> x;
  std::vector<double> w;
};
PanelNodes make_nodes(const std::vector<Panel>& panels);

// Integral and error estimate of node values f (laid out as make_nodes gives them).
struct PanelSum {
  double value = 0.0;
  double error = 0.0;
  double abs_sum = 0.0;  // sum |w f|, for a rounding estimate
};
PanelSum panel_sum(const PanelNodes& nodes, const double* f);

}  // namespace seakeep::acv_kernel::detail
