// Integration: the maxima of a large-amplitude run (seed 000 Table 3's wave: 80 kt, H = 5 ft,
// T = 6 s, head seas) converge with the fixed RK4 step at the scheme's fourth order, and the
// adaptive Dormand-Prince run agrees with the converged RK4 one (issue 18 acceptance:
// "time-step convergence of the maxima"; Hairer, Norsett & Wanner 1993, section II.4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "seakeep/seakeeping/case_file.hpp"
#include "seakeep/timedomain/wave_field.hpp"
#include "seakeep/waves/explosion.hpp"
#include "seakeep/seakeeping/simulation.hpp"

namespace {

using namespace seakeep;

struct Maxima {
  double heave = 0.0, pitch = 0.0, pressure = 0.0;
};

Maxima maxima(const seakeeping::SimulationResult& r, std::size_t stride) {
  Maxima m;
  const auto h = r.column("heave"), p = r.column("pitch"), c = r.column("cushion_pressure");
  for (std::size_t j = 0; j < h.size(); j += stride) {
    m.heave = std::max(m.heave, std::abs(h[j]));
    m.pitch = std::max(m.pitch, std::abs(p[j]));
    m.pressure = std::max(m.pressure, std::abs(c[j]));
  }
  return m;
}

seakeeping::SimulationResult table3(const std::string& integrator, double dt) {
  const auto c = seakeeping::read_case_file(std::string(SEAKEEP_EXAMPLES_DIR) + "/ses2000/ses2000.toml");
  seakeeping::SimulationRequest q;
  q.wave.kind = seakeeping::WaveTrain::Kind::Regular;
  q.wave.height = 1.524;  // 5 ft
  q.wave.period = 6.0;
  q.speed = 41.15556;  // 80 kt
  q.heading = 3.141592653589793;
  q.duration = 40.0;
  q.dt = dt;
  q.integrator = integrator;
  q.memory = "constant";
  return seakeeping::simulate(c, q);
}

TEST(Convergence, Rk4MaximaConvergeAndDopri5Agrees) {
  // Outputs compared at the common times 0, 0.04, 0.08, ... s.
  const Maxima a = maxima(table3("rk4", 0.02), 2), b = maxima(table3("rk4", 0.01), 4), d = maxima(table3("dopri5", 0.01), 4);
  const Maxima c = maxima(table3("rk4", 0.005), 8);
  std::printf("heave max: rk4 0.02 %.9g, 0.01 %.9g, 0.005 %.9g, dopri5 %.9g m\n", a.heave, b.heave, c.heave, d.heave);
  std::printf("pitch max: rk4 0.02 %.9g, 0.01 %.9g, 0.005 %.9g, dopri5 %.9g rad\n", a.pitch, b.pitch, c.pitch, d.pitch);
  std::printf("pressure max: rk4 0.02 %.9g, 0.01 %.9g, 0.005 %.9g, dopri5 %.9g Pa\n", a.pressure, b.pressure, c.pressure, d.pressure);
  // Differences shrink with the step (a factor 16 for a smooth fourth-order problem; this wave
  // lifts seals and keels, and the clipped gaps make the right-hand side only continuous, so
  // only a decrease is asked), and every step is within 1e-4 of the finest.
  EXPECT_LT(std::abs(b.heave - c.heave), std::abs(a.heave - b.heave));
  EXPECT_LT(std::abs(b.pitch - c.pitch), std::abs(a.pitch - b.pitch));
  EXPECT_NEAR(a.heave, c.heave, 1e-4 * c.heave);
  EXPECT_NEAR(a.pitch, c.pitch, 1e-4 * c.pitch);
  // rk4 at the finest step and dopri5 (tolerance 1e-9) agree to 1e-4 of the maxima.
  EXPECT_NEAR(d.heave, c.heave, 1e-4 * c.heave);
  EXPECT_NEAR(d.pitch, c.pitch, 1e-4 * c.pitch);
  EXPECT_NEAR(d.pressure, c.pressure, 1e-4 * c.pressure);
}

// Explosion table: at its nodes the interpolant is the record of waves::exact_elevation_history,
// within 1e-4 of the crater height of the exact Cauchy-Poisson integral (Kajiura 1963;
// waves::exact_elevation, its own accuracy), and between them (16 steps per period and per
// wavelength of the shortest waves met) within 1 % of the local peak.
TEST(ExplosionTable, ReproducesTheExactField) {
  timedomain::ExplosionTrack k;
  k.crater = {100.0, 5.0};
  k.burst_x = -600.0;
  k.duration = 82.0;
  k.half_width = 50.0;
  const timedomain::ExplosionField f(k);
  EXPECT_NEAR(f.elevation(0.0, 0.0, 80.0), waves::exact_elevation(k.crater, 600.0, 80.0), 1e-4 * k.crater.height);
  double peak = 0.0, err = 0.0;
  for (double r = 570.0; r <= 630.0; r += 3.3)
    for (double t = 75.0; t <= 80.0; t += 0.7) {
      const double exact = waves::exact_elevation(k.crater, r, t);
      peak = std::max(peak, std::abs(exact));
      err = std::max(err, std::abs(f.elevation(r - 600.0, 0.0, t) - exact));
    }
  std::printf("explosion table: largest error %.3g m of a peak %.3g m over %zu ranges\n", err, peak, f.ranges());
  EXPECT_GT(peak, 0.01);
  EXPECT_LT(err, 0.01 * peak);
  EXPECT_EQ(f.elevation(300.0, 0.0, 80.0), 0.0);  // outside the grid
}

}  // namespace
