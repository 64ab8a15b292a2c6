// The strut wave-making coefficient C_w(omega^2 s / g) of the report (Stahl & Zarnick 1979, ZERO's
// CWPTS, read from Frank close-fit results, its Fig. 4) beside our own Frank solver: a thin
// vertical plate of draft s swaying, C_w = b22 / ((pi/2) rho omega s^2) per unit chord (report
// eq. 31). The plate is a rectangle of beam t s; the thickness error is linear in t, so two
// thicknesses extrapolate to the plate (t -> 0). Links strip + foils; the table is docs/foils.md's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "seakeep/core/constants.hpp"
#include "seakeep/foils/viscous.hpp"
#include "seakeep/strip/frank.hpp"

using namespace seakeep;

namespace {

constexpr double kRho = 1025.0, kG = 9.80665;

struct Cw {
  double value, energy_ratio;
};

Cw frank_cw(double thickness, double nu_s) {
  strip::FrankOptions opt;
  opt.segments = 96;
  const double draft = 1.0, omega = std::sqrt(nu_s * kG / draft);
  const auto r = strip::FrankSolver(strip::rectangle_section(thickness * draft, draft), opt).solve(omega);
  return {r.b22 / (0.5 * core::kPi * kRho * omega * draft * draft), r.energy_ratio_22};
}

}  // namespace

TEST(FoilStrutCw, FrankThinPlateBesideReportTable) {
  const std::vector<double> nus{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.5, 2.0, 3.0};
  std::printf("| nu s | C_w Frank t=0.05 | t=0.025 | t=0.0125 | plate (t->0) | report |\n|---|---|---|---|---|---|\n");
  double peak = 0.0, peak_nu = 0.0, previous = 0.0;
  for (double nu : nus) {
    const Cw a = frank_cw(0.05, nu), b = frank_cw(0.025, nu), c = frank_cw(0.0125, nu);
    const double plate = 2.0 * b.value - a.value, report = foils::strut_wave_coefficient(nu);
    std::printf("| %.1f | %.4f | %.4f | %.4f | %.4f | %.4f |\n", nu, a.value, b.value, c.value, plate, report);
    SCOPED_TRACE("nu s = " + std::to_string(nu));
    // Each solution passes the energy check: pressure and far-field damping agree.
    for (const Cw& x : {a, b, c}) EXPECT_NEAR(x.energy_ratio, 1.0, 0.01);
    // The thickness error is linear: the extrapolation from t = 0.05, 0.025 predicts t = 0.0125.
    EXPECT_NEAR(c.value, 0.5 * (b.value + plate), 0.01 * c.value);
    if (nu <= 1.0) {
      if (plate > peak) peak = plate, peak_nu = nu;
      if (nu <= 0.7) {
        EXPECT_GT(plate, previous);  // rises from C_w(0) = 0 to the peak
      }
      previous = plate;
      // Cross-code: the report's curve (two decimals off a figure of Frank results) and ours,
      // except the report's 0.24 at nu s = 0.1, which breaks its own rise from 0 (0.24, 0.11,
      // 0.31 ...): our plate gives 0.02 there, the likely printed value.
      if (nu >= 0.2) {
        EXPECT_NEAR(plate, report, 0.2);
      } else {
        EXPECT_LT(plate, 0.05);
      }
    }
  }
  // The peak: report 1.25 at nu s = 0.7.
  EXPECT_GE(peak_nu, 0.7);
  EXPECT_LE(peak_nu, 0.8);
  EXPECT_NEAR(peak, 1.25, 0.1 * 1.25);
}
