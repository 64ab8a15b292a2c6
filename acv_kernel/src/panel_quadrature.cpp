#include "panel_quadrature.hpp"

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/legendre.hpp>
#include <cmath>

namespace seakeep::acv_kernel::detail {

const GaussRule& gauss_rule() {
  static const GaussRule rule = [] {
    GaussRule r;
    using G = boost::math::quadrature::gauss<double, kPanelPoints>;
    const auto& ab = G::abscissa();  // non-negative half, ascending from 0 (N even: no 0 node)
    const auto& wt = G::weights();
    constexpr int half = kPanelPoints / 2;
    for (int i = 0; i < half; ++i) {
      r.x[half - 1 - i] = -ab[i];
      r.w[half - 1 - i] = wt[i];
      r.x[half + i] = ab[i];
      r.w[half + i] = wt[i];
    }
    for (int i = 0; i < kPanelPoints; ++i) {
      const int m1 = kPanelPoints - 1;
      const int m2 = kPanelPoints - 2;
      r.e1[i] = 0.5 * (2 * m1 + 1) * r.w[i] * boost::math::legendre_p(m1, r.x[i]);
      r.e2[i] = 0.5 * (2 * m2 + 1) * r.w[i] * boost::math::legendre_p(m2, r.x[i]);
    }
    return r;
  }();
  return rule;
}

PanelNodes make_nodes(const std::vector<Panel>& panels) {
  const GaussRule& g = gauss_rule();
  PanelNodes n;
  n.panels = panels;
  n.x.reserve(panels.size() * kPanelPoints);
  n.w.reserve(panels.size() * kPanelPoints);
  for (const Panel& p : panels) {
    const double mid = 0.5 * (p.a + p.b);
    const double half = 0.5 * (p.b - p.a);
    for (int i = 0; i < kPanelPoints; ++i) {
      n.x.push_back(mid + half * g.x[i]);
      n.w.push_back(half * g.w[i]);
    }
  }
  return n;
}

PanelSum panel_sum(const PanelNodes& nodes, const double* f) {
  const GaussRule& g = gauss_rule();
  PanelSum s;
  std::size_t k = 0;
  for (const Panel& p : nodes.panels) {
    const double half = 0.5 * (p.b - p.a);
    double c1 = 0.0;
    double c2 = 0.0;
    for (int i = 0; i < kPanelPoints; ++i, ++k) {
      const double v = nodes.w[k] * f[k];
      s.value += v;
      s.abs_sum += std::abs(v);
      c1 += g.e1[i] * f[k];
      c2 += g.e2[i] * f[k];
    }
    s.error += half * (std::abs(c1) + std::abs(c2));
  }
  return s;
}

}  // namespace seakeep::acv_kernel::detail
