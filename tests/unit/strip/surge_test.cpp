// Surge estimates (strip/surge.hpp): Lamb's spheroid coefficient and the sectional pressure areas.
#include <gtest/gtest.h>

#include <cmath>

#include "seakeep/core/error.hpp"
#include "seakeep/strip/surge.hpp"

namespace seakeep::strip {
namespace {

TEST(SurgeAddedMass, LambsProlateSpheroidTable) {
  // Lamb, Hydrodynamics (1932) sect. 373, k1 for the ratio of axes a/b (3 digits).
  const double table[][2] = {{1.50, 0.305}, {2.00, 0.209}, {2.51, 0.156}, {2.99, 0.122}, {3.99, 0.082},
                             {4.99, 0.059}, {6.01, 0.045}, {6.97, 0.036}, {8.01, 0.029}, {9.97, 0.021}};
  for (const auto& row : table) EXPECT_NEAR(spheroid_surge_coefficient(row[0]), row[1], 1.5e-3) << row[0];
  // The sphere: 1/2 exactly; the series and closed-form branches meet at e = 0.5 (a/b = 2/sqrt 3).
  EXPECT_NEAR(spheroid_surge_coefficient(1.0), 0.5, 1e-15);
  const double r = 2.0 / std::sqrt(3.0);
  EXPECT_NEAR(spheroid_surge_coefficient(r * (1.0 - 1e-12)), spheroid_surge_coefficient(r * (1.0 + 1e-12)), 1e-10);
  EXPECT_THROW(spheroid_surge_coefficient(0.5), core::InputError);
}

TEST(SurgePressure, RectangleMatchesTheSeparableIntegrals) {
  // S = (1 - e^{-kT}) / k * 2 sin(a B/2) / a and S_z = int z e^{kz} dz * 2 sin(a B/2) / a.
  const double b = 2.0, t = 1.0;
  std::vector<Point> off{{0.0, -t}};
  for (int i = 0; i <= 40; ++i) off.emplace_back(0.5 * b, -t + t * i / 40.0);
  const auto s0 = surge_pressure(off, 0.0, 0.0);
  EXPECT_NEAR(s0.area, b * t, 1e-14);
  EXPECT_NEAR(s0.moment, -0.5 * b * t * t, 1e-14);
  for (double k : {0.3, 1.0, 2.5})
    for (double s : {0.0, 0.5, 1.0}) {
      const double a = k * s, ya = a > 0.0 ? 2.0 * std::sin(0.5 * a * b) / a : b;
      const double iz = (1.0 - std::exp(-k * t)) / k;
      const double izz = -1.0 / (k * k) + std::exp(-k * t) * (t / k + 1.0 / (k * k));
      const auto sp = surge_pressure(off, k, s);
      EXPECT_NEAR(sp.area, iz * ya, 1e-9 * b * t) << k << " " << s;
      EXPECT_NEAR(sp.moment, izz * ya, 1e-9 * b * t * t) << k << " " << s;
    }
}

TEST(SurgePressure, TriangleAreaAndCentroid) {
  // V section of beam B and draft T: area B T / 2, centroid T/3 below the waterline.
  const double b = 3.0, t = 1.5;
  const auto sp = surge_pressure({{0.0, -t}, {0.5 * b, 0.0}}, 0.0, 0.0);
  EXPECT_NEAR(sp.area, 0.5 * b * t, 1e-14);
  EXPECT_NEAR(sp.moment / sp.area, -t / 3.0, 1e-14);
}

}  // namespace
}  // namespace seakeep::strip
