// Cushion-generated waves by the kernel-table convolution (timedomain/vehicle_waves.hpp; seed 001
// eqs. 96-100; docs/simulation.md "Cushion-generated waves"): the convolution's static limit and
// its rate against exact forms, and the coupled ACV run (equilibrium, stability, refusals).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <memory>
#include <unistd.h>

#include "seakeep/acv_kernel/kernel_table.hpp"
#include "seakeep/acv_kernel/vehicle_waves.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/seakeeping/case_file.hpp"
#include "seakeep/seakeeping/simulation.hpp"
#include "seakeep/timedomain/vehicle_waves.hpp"

namespace {

using namespace seakeep;
namespace fs = std::filesystem;

// A table on the report's convolution times (eq. 98) for step dtau and history nt dtau.
acv_kernel::KernelTable convolution_table(double depth, double dtau, int nt, double rx_max, double ry_max) {
  acv_kernel::TableSpec s;
  s.params = {depth, 5.0, 0.5};
  const auto times = acv_kernel::convolution_times(dtau, nt);
  s.times.assign(times.begin() + 1, times.end());
  for (double r = 0.0; r <= rx_max + 1e-9; r += 0.1) s.rx.push_back(r);
  for (double r = 0.0; r <= ry_max + 1e-9; r += 0.1) s.ry.push_back(r);
  s.tol = 1e-7;
  return acv_kernel::generate_table(s);
}

constexpr double kRhoG = 1025.0 * 9.80665;

// A pressure held long enough leaves the hydrostatic depression of the pressure distribution,
// zeta = -dp P(x, y) / (rho g) (the steady linear free surface under a stationary pressure; the
// limit Gamma(0, 0) = 1 of docs/cushion.md 2.7). Doctors' patch: P = (1/4) [tanh a(x+1) - tanh
// a(x-1)] [tanh a(y+b) - tanh a(y-b)] in units of the half-length (docs/theory/acv_kernel.md 1).
// Deep water, history 20 time units (what the truncated history leaves out: 4e-5 of the centre's
// depression, measured).
TEST(VehicleWaves, HeldPressureLeavesTheHydrostaticDepression) {
  const double a = 6.096, alpha = 5.0, beta = 0.5, dp = 100.0, p0 = 1000.0;
  auto table = std::make_shared<const acv_kernel::KernelTable>(convolution_table(acv_kernel::kDeepWater, 0.25, 80, 2.0, 1.0));
  const auto m = timedomain::vehicle_wave_model("test table", table, {0.0}, {0.0}, {2.0 * a}, {2.0 * beta * a}, {p0},
                                                1025.0, 9.80665);
  // p0 + dp from t = 0 (the first sample) on, hovering at the origin, heading 0.
  timedomain::VehicleWaveHistory held(1);
  for (int i = 0; i <= 3000; ++i) {
    const double p = p0 + dp;
    held.push(0.01 * i * m.time_unit, 0.0, 0.0, 0.0, &p);
  }
  auto patch = [&](double x, double y) {
    return 0.25 * (std::tanh(alpha * (x + 1.0)) - std::tanh(alpha * (x - 1.0))) *
           (std::tanh(alpha * (y + beta)) - std::tanh(alpha * (y - beta)));
  };
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, std::pair{0.5, 0.2}, std::pair{1.0, 0.0}}) {
    const auto w = timedomain::vehicle_wave(m, held, x * a, y * a, 25.0 * m.time_unit);
    EXPECT_NEAR(w.eta, -dp * patch(x, y) / kRhoG, 2e-3 * dp / kRhoG) << x << ", " << y;
  }
}

// The rate (the convolution with d KS / ds by central differences on the kernel's times) and the
// time derivative of the elevation (a central difference of the convolution itself) are two
// discretisations of the same d zeta / dt: while the pressure ramps up they agree, and their
// difference falls with the kernel step (depth h = 2, steps 0.2 and 0.1). Measured: 5.5 % and
// 2.8 %, first order: the kernel rises steeply over the first steps after the impulse, where
// neither the Simpson sum nor the differences are smooth.
TEST(VehicleWaves, RateAgreesWithTheDerivativeAndConverges) {
  const double a = 6.096, dp = 100.0, p0 = 1000.0;
  double worst[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    const double dtau = k == 0 ? 0.2 : 0.1;
    auto table = std::make_shared<const acv_kernel::KernelTable>(
        convolution_table(2.0, dtau, static_cast<int>(std::lround(8.0 / dtau)), 1.0, 0.5));
    const auto m = timedomain::vehicle_wave_model("test table", table, {0.0}, {0.0}, {2.0 * a}, {a}, {p0}, 1025.0, 9.80665);
    const double tu = m.time_unit;
    timedomain::VehicleWaveHistory ramp(1);  // dp t / (3 time units), then held
    for (int i = 0; i <= 2000; ++i) {
      const double t = 0.01 * i * tu, p = p0 + dp * std::min(1.0, t / (3.0 * tu));
      ramp.push(t, 0.0, 0.0, 0.0, &p);
    }
    for (double t : {2.0, 4.0, 6.0}) {
      const double h = 0.02 * tu;
      const double fd = (timedomain::vehicle_wave(m, ramp, 0.0, 0.0, t * tu + h).eta -
                         timedomain::vehicle_wave(m, ramp, 0.0, 0.0, t * tu - h).eta) / (2.0 * h);
      worst[k] = std::max(worst[k], std::abs(timedomain::vehicle_wave(m, ramp, 0.0, 0.0, t * tu).eta_t - fd) * kRhoG * tu / dp);
    }
  }
  std::printf("rate against derivative: %.3g at dtau 0.2, %.3g at 0.1 (of dp / rho g per time unit)\n", worst[0], worst[1]);
  EXPECT_LT(worst[1], 0.05);
  EXPECT_LT(worst[1], 0.6 * worst[0]);
}

// The ACV example hovering with its cushion-generated waves (deep water, kernel step 0.05 units =
// 0.039 s, history 3 units): calm water stays at rest (p = p0 exactly: no perturbation to
// convolve), and in a small head-sea wave the coupled run stays bounded without growing (the
// explicit coupling's failure mode is a growing 5 Hz pressure oscillation). A coarse kernel step
// or a time step above half the kernel's is refused.
TEST(VehicleWaves, AcvHoverIsStableAndCoarseStepsAreRefused) {
  const fs::path dir = fs::temp_directory_path() / ("seakeep_vehicle_waves_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string fine = (dir / "fine.skt").string(), coarse = (dir / "coarse.skt").string();
  acv_kernel::write_table(fine, convolution_table(acv_kernel::kDeepWater, 0.05, 60, 3.2, 1.8));
  acv_kernel::write_table(coarse, convolution_table(acv_kernel::kDeepWater, 0.25, 4, 3.2, 1.8));
  const auto c = seakeeping::read_case_file(std::string(SEAKEEP_EXAMPLES_DIR) + "/acv_jeff/acv_jeff.toml");
  seakeeping::SimulationRequest q;
  q.speed = 0.0;
  q.dt = 0.01;
  q.integrator = "rk4";
  q.kernel_table = fine;
  q.wave.kind = seakeeping::WaveTrain::Kind::Calm;
  q.duration = 20.0;
  const auto calm = seakeeping::simulate(c, q);
  for (const char* col : {"heave", "pitch", "roll"})
    for (double v : calm.column(col)) ASSERT_LT(std::abs(v), 1e-9) << col;
  q.wave.kind = seakeeping::WaveTrain::Kind::Regular;
  q.wave.height = 0.5;
  q.wave.period = 6.0;
  q.duration = 40.0;
  const auto r = seakeeping::simulate(c, q);
  const auto t = r.column("t"), p = r.column("cushion_pressure"), heave = r.column("heave");
  auto swing = [&](const std::vector<double>& v, double from, double to) {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= from && t[i] <= to) {
        lo = std::min(lo, v[i]);
        hi = std::max(hi, v[i]);
      }
    return hi - lo;
  };
  const double p0 = p.front();
  EXPECT_LT(swing(p, 28.0, 40.0), 1.15 * swing(p, 16.0, 28.0));  // two periods each: no growth
  EXPECT_LT(swing(p, 16.0, 40.0), 0.5 * p0);
  EXPECT_GT(swing(heave, 16.0, 40.0), 0.1 * q.wave.height);  // the craft follows the wave
  q.kernel_table = coarse;
  EXPECT_THROW(seakeeping::simulate(c, q), core::InputError);
  q.kernel_table = fine;
  q.dt = 0.05;
  EXPECT_THROW(seakeeping::simulate(c, q), core::InputError);
  fs::remove_all(dir);
}

}  // namespace
