// Closed-form spanwise integrals (foils/src/span_integrals.hpp) against composite Gauss-Legendre
// quadrature of the integrands, and the series branch against the closed form where both hold.
#include "span_integrals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace seakeep::foils::detail {
namespace {

using cd = std::complex<double>;

// 5-point Gauss-Legendre on n panels of [-h, h] (exact for degree 9 per panel).
template <class F>
auto quad(F f, double h, int n) {
  const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
  decltype(f(0.0)) sum{};
  const double d = 2.0 * h / n;
  for (int p = 0; p < n; ++p)
    for (int i = 0; i < 5; ++i) sum += 0.5 * d * w[i] * f(-h + d * (p + 0.5 + 0.5 * x[i]));
  return sum;
}

TEST(SpanIntegrals, ExponentialMoments) {
  for (cd g : {cd(0.0, 0.0), cd(0.3, -0.2), cd(0.249, 0.0), cd(0.251, 0.0), cd(1.5, -0.8), cd(-0.05, 2.0)}) {
    const double s = 2.0;
    const SpanMoments m = exp_moments(g, s);
    const cd q0 = quad([&](double y) { return std::exp(g * y); }, 1.0, 64);
    const cd q1 = quad([&](double y) { return y * std::exp(g * y); }, 1.0, 64);
    EXPECT_NEAR(std::abs(m.m0 - q0), 0.0, 1e-14 * std::abs(q0)) << g;
    EXPECT_NEAR(std::abs(m.m1 - q1), 0.0, 1e-14 * std::max(1.0, std::abs(q1))) << g;
  }
}

// |A + B y| has a kink where it vanishes (B A* real): many panels there; otherwise smooth.
TEST(SpanIntegrals, AbsLinearMomentsExact) {
  struct Case {
    cd a, b;
  };
  for (const Case c : {Case{cd(1.0, 0.5), cd(0.2, -0.4)}, Case{cd(0.0, 0.0), cd(0.3, 0.1)},
                       Case{cd(0.5, 0.0), cd(-1.0, 0.0)}, Case{cd(0.2, 0.3), cd(0.0, 0.0)},
                       Case{cd(2.0, 1.0), cd(1e-5, 2e-5)}, Case{cd(0.1, 0.0), cd(0.0, 1.0)}}) {
    const double s = 3.0;
    const AbsMoments m = abs_linear_moments(c.a, c.b, s);
    const double h = 0.5 * s;
    const auto f = [&](double y) { return std::abs(c.a + c.b * y); };
    const double q0 = quad(f, h, 20000), q1 = quad([&](double y) { return y * f(y); }, h, 20000),
                 q2 = quad([&](double y) { return y * y * f(y); }, h, 20000);
    const double scale = std::abs(c.a) * s + std::abs(c.b) * s * s;
    EXPECT_NEAR(m.m0, q0, 1e-10 * scale) << c.a << c.b;
    EXPECT_NEAR(m.m1, q1, 1e-10 * scale * s) << c.a << c.b;
    EXPECT_NEAR(m.m2, q2, 1e-10 * scale * s * s) << c.a << c.b;
  }
}

// The report's eq. 26 expands |v| to first order: f = H1 + H2 y', H1 = |A|, H2 = Re(A B*)/|A|.
// For small roll the exact moments agree with H1 s, H2 s^3/12, H1 s^3/12 to second order.
TEST(SpanIntegrals, ReducesToReportFirstOrderForm) {
  const cd a(0.8, 0.3), b(0.01, 0.004);
  const double s = 2.0;
  const AbsMoments m = abs_linear_moments(a, b, s);
  const double h1 = std::abs(a), h2 = (a * std::conj(b)).real() / h1;
  EXPECT_NEAR(m.m0, h1 * s, 1e-6 * h1 * s);
  EXPECT_NEAR(m.m1, h2 * s * s * s / 12.0, 1e-6 * h1 * s * s);
  EXPECT_NEAR(m.m2, h1 * s * s * s / 12.0, 1e-6 * h1 * s * s * s);
}

}  // namespace
}  // namespace seakeep::foils::detail
