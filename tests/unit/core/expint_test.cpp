// E1(z), e^z E1(z) and the wave term P(u) against mpmath reference values
// (tests/unit/core/data/expint_reference.csv, written by tools/gen_expint_reference.py), plus the
// identities the Green function relies on: P continuous across the negative real axis, reflection
// symmetry, dP/du = P - 1/u, and the 2 pi i jump of E1 across its cut.
#include "seakeep/core/expint.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#ifndef SEAKEEP_TEST_DATA_DIR
#error "SEAKEEP_TEST_DATA_DIR must point at tests/unit/core/data"
#endif

namespace {

using cd = std::complex<double>;
using seakeep::core::expint_e1;
using seakeep::core::expint_e1_scaled;
using seakeep::core::wave_term_p;
constexpr double kPi = std::numbers::pi;
const cd kI(0.0, 1.0);

struct reference_row {
  cd z, e1, e1s, p;
};

std::vector<reference_row> read_reference() {
  const std::string path = std::string(SEAKEEP_TEST_DATA_DIR) + "/expint_reference.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::vector<reference_row> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // first non-comment line names the columns
      EXPECT_EQ(line, "re,im,e1_re,e1_im,e1s_re,e1s_im,p_re,p_im");
      header = false;
      continue;
    }
    std::vector<double> v;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) v.push_back(std::strtod(field.c_str(), nullptr));
    EXPECT_EQ(v.size(), 8u) << line;
    if (v.size() != 8) continue;
    rows.push_back({{v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}, {v[6], v[7]}});
  }
  return rows;
}

// Relative error; values outside the double range must come out as overflow (inf) or underflow.
double error(cd got, cd ref) {
  const double scale = std::abs(ref);
  if (!std::isfinite(scale)) return std::isinf(std::abs(got)) ? 0.0 : 1.0;
  if (scale < 1e-290) return std::abs(got - ref) <= 1e-300 ? 0.0 : 1.0;
  return std::abs(got - ref) / scale;
}

std::string where(cd z) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << z.real() << ", " << z.imag() << ")";
  return s.str();
}

TEST(Expint, MatchesMpmathReference) {
  const std::vector<reference_row> rows = read_reference();
  ASSERT_GT(rows.size(), 600u);
  struct worst {
    const char* name;
    double err = 0.0;
    cd z;
  } w[3] = {{"E1", 0.0, {}}, {"e^z E1", 0.0, {}}, {"P", 0.0, {}}};
  for (const reference_row& r : rows) {
    const double e[3] = {error(expint_e1(r.z), r.e1), error(expint_e1_scaled(r.z), r.e1s),
                         error(wave_term_p(r.z), r.p)};
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(e[k], 1e-13) << w[k].name << " at z = " << where(r.z);
      if (!(e[k] <= w[k].err)) w[k] = {w[k].name, e[k], r.z};
    }
  }
  for (const auto& x : w)
    std::cout << "[ worst    ] " << x.name << ": relative error " << x.err
              << " at z = " << where(x.z) << "\n";
}

// The sides of the cut follow the sign bit of Im z (+0.0 upper, -0.0 lower).
TEST(Expint, NegativeRealAxisSides) {
  const double x = 2.0;  // E1(-2 +- i0) = -Ei(2) -+ i pi, Ei(2) = 4.95423435600189016...
  const cd upper = expint_e1(cd(-x, 0.0)), lower = expint_e1(cd(-x, -0.0));
  EXPECT_NEAR(upper.real(), -4.954234356001890163, 1e-15 * 4.96);
  EXPECT_EQ(upper.imag(), -kPi);
  EXPECT_EQ(lower.real(), upper.real());
  EXPECT_EQ(lower.imag(), kPi);
  // P is real there and the same from both sides.
  const cd pu = wave_term_p(cd(-x, 0.0)), pl = wave_term_p(cd(-x, -0.0));
  EXPECT_EQ(pu.imag(), 0.0);
  EXPECT_EQ(pl.imag(), 0.0);
  EXPECT_EQ(pu.real(), pl.real());
  EXPECT_NEAR(pu.real(), -std::exp(-x) * 4.954234356001890163, 1e-15);
}

// Jump across the cut: E1(-x - i0) - E1(-x + i0) = 2 pi i (analytic continuation, DLMF 6.4).
TEST(Expint, BranchJumpIsTwoPiI) {
  for (double x = 1e-6; x < 700.0; x *= 1.7) {
    const cd jump = expint_e1(cd(-x, -0.0)) - expint_e1(cd(-x, 0.0));
    EXPECT_NEAR(jump.real(), 0.0, 1e-14 * std::abs(expint_e1(cd(-x, 0.0)))) << x;
    EXPECT_NEAR(jump.imag(), 2.0 * kPi, 1e-14 * std::abs(expint_e1(cd(-x, 0.0)))) << x;
    // Off the axis by eps the jump is 2 pi i - 2 i eps E1'(-x), E1'(z) = -e^{-z}/z.
    const double eps = 1e-12;
    const cd off = expint_e1(cd(-x, -eps)) - expint_e1(cd(-x, eps));
    const cd expected = 2.0 * kPi * kI - 2.0 * kI * eps * (std::exp(x) / x);
    EXPECT_LE(std::abs(off - expected), 1e-13 * std::abs(expint_e1(cd(-x, eps)))) << x;
  }
}

// P(-x + i eps) and P(-x - i eps) agree: P is analytic across the negative real axis. They differ
// only by the slope term 2 i eps P'(-x), which is below 1e-12 |P| for x >= 5 (near 0, P' ~ 1/x).
TEST(Expint, WaveTermContinuousAcrossNegativeAxis) {
  const double eps = 1e-12;
  for (double x = 1e-4; x < 1e3; x *= 1.37) {
    const cd above = wave_term_p(cd(-x, eps)), below = wave_term_p(cd(-x, -eps));
    const cd on = wave_term_p(cd(-x, 0.0));
    // The two sides differ by 2 i eps P'(-x) with P' = P - 1/u (an O(eps) slope, not a jump).
    const cd slope = 2.0 * kI * eps * (on + 1.0 / x);
    EXPECT_LE(std::abs(above - below - slope), 1e-13 * std::abs(on)) << x;
    if (x >= 5.0) {
      EXPECT_LE(std::abs(above - below), 1e-12 * std::abs(on)) << x;
    }
  }
}

// E1(conj z) = conj E1(z) off the cut (and the same for e^z E1 and P).
TEST(Expint, ReflectionSymmetry) {
  for (double r = 1e-5; r < 5e3; r *= 2.3) {
    for (double t = 0.05; t < kPi; t += 0.37) {
      const cd z = std::polar(r, t);
      for (auto f : {expint_e1, expint_e1_scaled, wave_term_p}) {
        const cd a = f(std::conj(z)), b = std::conj(f(z));
        if (std::isfinite(std::abs(b))) {
          EXPECT_LE(std::abs(a - b), 1e-15 * std::abs(b)) << where(z);
        }
      }
    }
  }
}

// dP/du = P - 1/u, by central differences (h ~ eps^{1/3} |u|, truncation and rounding ~1e-10).
TEST(Expint, WaveTermDerivative) {
  const cd points[] = {{-0.5, 0.3},  {-3.0, 1.0},   {-10.0, 0.01}, {-20.0, 15.0}, {0.0, 2.0},
                       {-7.6, 0.2},  {-30.0, 0.0},  {-1.5, -4.0},  {-2.9, 5.9},   {-60.0, -3.0},
                       {-0.37, 0.0}, {-15.0, -2.0}};
  for (const cd u : points) {
    const double h = 1e-5 * std::max(1.0, std::abs(u));
    const cd fd = (wave_term_p(u + h) - wave_term_p(u - h)) / (2.0 * h);
    const cd exact = wave_term_p(u) - 1.0 / u;
    EXPECT_LE(std::abs(fd - exact), 1e-8 * (std::abs(exact) + std::abs(wave_term_p(u))))
        << where(u);
  }
}

TEST(Expint, SpecialArguments) {
  EXPECT_THROW(expint_e1(0.0), std::domain_error);
  EXPECT_THROW(expint_e1_scaled(cd(0.0, -0.0)), std::domain_error);
  EXPECT_THROW(wave_term_p(cd(-0.0, 0.0)), std::domain_error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(expint_e1(cd(nan, 1.0)).real()));
  EXPECT_TRUE(std::isnan(wave_term_p(cd(1.0, std::numeric_limits<double>::infinity())).imag()));
  // E1(1) = 0.21938393439552027368 (A&S table 5.1), real on the positive axis.
  EXPECT_NEAR(expint_e1(1.0).real(), 0.21938393439552027368, 2e-15 * 0.22);
  EXPECT_EQ(expint_e1(1.0).imag(), 0.0);
  // P = -e^u Ei(-u) vanishes at u0 = -0.372507410781366634 (Ei(x0) = 0), increasing through it.
  const double u0 = -0.372507410781366634;
  EXPECT_LE(std::abs(wave_term_p(u0)), 1e-16);
  EXPECT_LT(wave_term_p(u0 - 1e-9).real(), 0.0);
  EXPECT_GT(wave_term_p(u0 + 1e-9).real(), 0.0);
}

}  // namespace
