// Two qualitative findings of Tetra Tech 1977 (seed 000) checked on the nonlinear time-domain model
// with the shipped 2000-ton SES (issue 18 acceptance; docs/seed_findings.md has the runs, the
// numbers and the verdicts).
//  (a) section 6.3, Fig. 17: at 50 kt in head seas, wavelength / cushion length 2.15, "very close
//      to the wave pumping condition of 2", heave and pitch are largest and "diverging". Our model
//      shows the peak there but a bounded, periodic response (finding partly reproduced).
//  (b) sections 6.2 (Table 3, Fig. 10) and 7.4: heave alleviation by the vent law of eq. 50 with
//      c1 = -1.34 ft s^2 reduces the cushion pressure oscillation and the heave excursion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "seakeep/core/constants.hpp"
#include "seakeep/seakeeping/case_file.hpp"
#include "seakeep/seakeeping/simulation.hpp"
#include "seakeep/seakeeping/solve.hpp"

namespace {

using namespace seakeep;
using core::kGravity;
using core::kPi;

constexpr double kFt = 0.3048, kKnot = 1852.0 / 3600.0;
constexpr double kCushionLength = 240.0 * kFt;  // S0 section 6.1 (the example's cell length)
constexpr double kC1 = -1.34 * kFt;             // S0 eq. 50 constant, -1.34 ft s^2 in m s^2

seakeeping::RaoCase ses() {
  return seakeeping::read_case_file(std::string(SEAKEEP_EXAMPLES_DIR) + "/ses2000/ses2000.toml");
}

seakeeping::SimulationResult head_sea_run(const seakeeping::RaoCase& c, double height, double period, double speed,
                                          double duration) {
  seakeeping::SimulationRequest q;
  q.wave.kind = seakeeping::WaveTrain::Kind::Regular;
  q.wave.height = height;
  q.wave.period = period;
  q.speed = speed;
  q.heading = kPi;  // head seas (docs/conventions.md)
  q.duration = duration;
  q.dt = 0.02;
  q.integrator = "rk4";  // S0 section 5.3's scheme
  q.threads = 1;
  return seakeeping::simulate(c, q);
}

// Peak-to-peak and mean of a column over t0 <= t < t1.
struct Window {
  double pp = 0.0, mean = 0.0;
};
Window window(const seakeeping::SimulationResult& r, const std::string& name, double t0, double t1) {
  const auto t = r.column("t"), x = r.column(name);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0.0;
  int n = 0;
  for (std::size_t j = 0; j < t.size(); ++j) {
    if (t[j] < t0 || t[j] >= t1) continue;
    lo = std::min(lo, x[j]);
    hi = std::max(hi, x[j]);
    sum += x[j];
    ++n;
  }
  return {hi - lo, sum / n};
}

// Deep-water wave of wavelength ratio * L_c: period and encounter frequency at speed U in head seas.
double period_of_ratio(double ratio) { return std::sqrt(2.0 * kPi * ratio * kCushionLength / kGravity); }
double ratio_of_encounter_period(double te, double speed) {
  // omega_e = omega + omega^2 U / g (head seas), solved for omega; lambda = 2 pi g / omega^2.
  const double we = 2.0 * kPi / te;
  const double w = kGravity / (2.0 * speed) * (std::sqrt(1.0 + 4.0 * speed * we / kGravity) - 1.0);
  return 2.0 * kPi * kGravity / (w * w) / kCushionLength;
}

// (a) S0 section 6.3: 50 kt, head seas, the section's 6-ft wave (Figs. 11-14; Fig. 17's own height
// is in the illegible Table 4). The response must peak between the wave pumping condition
// lambda / L_c = 2 that S0 names and the wavelength whose encounter period is S0's pitch natural
// period of ~4.3 s (section 6.3), 2.51 at 50 kt: the two mechanisms S0's Fig. 17 sits between.
// The pitch at the peak must exceed the wave slope: a craft contouring the wave quasi-statically
// pitches by at most the slope (docs/cushion.md 2.4), so more is dynamic amplification.
TEST(SeedFindings, HeadSeaResponsePeaksBetweenPumpingAndPitchResonance) {
  const auto c = ses();
  const double speed = 50.0 * kKnot, height = 6.0 * kFt;
  const std::vector<double> ratios = {1.5, 1.7, 1.9, 2.0, 2.1, 2.15, 2.2, 2.3, 2.4, 2.6, 2.8, 3.0};
  std::vector<double> heave, pitch;
  for (double ratio : ratios) {
    const auto r = head_sea_run(c, height, period_of_ratio(ratio), speed, 200.0);
    const double k = 2.0 * kPi / (ratio * kCushionLength);
    heave.push_back(window(r, "heave", 100.0, 200.0).pp / height);
    pitch.push_back(0.5 * window(r, "pitch", 100.0, 200.0).pp / (k * 0.5 * height));  // amplitude / wave slope
    std::printf("lambda/Lc %.2f  T %.3f s  heave pp/H %.3f  pitch amplitude/slope %.3f\n", ratio,
                period_of_ratio(ratio), heave.back(), pitch.back());
  }
  const double lower = 2.0, upper = ratio_of_encounter_period(4.3, speed);
  const auto ih = std::max_element(heave.begin(), heave.end()) - heave.begin();
  const auto ip = std::max_element(pitch.begin(), pitch.end()) - pitch.begin();
  std::printf("heave peak at %.2f, pitch peak at %.2f; band [%.2f, %.2f]\n", ratios[ih], ratios[ip], lower, upper);
  EXPECT_GE(ratios[ih], lower);
  EXPECT_LE(ratios[ih], upper);
  EXPECT_GE(ratios[ip], lower);
  EXPECT_LE(ratios[ip], upper);
  EXPECT_GT(pitch[ip], 1.0);
}

// (a) S0 section 6.3 calls Fig. 17's motions "diverging". In a forced system with positive damping
// the response settles to a periodic state instead; exponential growth of even 1 % per encounter
// period would add 30 % over the 26 encounter periods (3.8 s) of a 100 s window. So at lambda / L_c
// = 2.15 the peak-to-peak of the last 100 s must stay within 20 % of the 100 s before (bounded,
// not diverging). S0's other Fig. 17 remarks do hold: the immersion stays deeper than nominal
// (mean heave below the equilibrium) and the leakage lowers the mean cushion pressure.
TEST(SeedFindings, HeadSeaMotionsAtTwoPointOneFiveSaturate) {
  const auto c = ses();
  const double speed = 50.0 * kKnot, height = 6.0 * kFt;
  const auto r = head_sea_run(c, height, period_of_ratio(2.15), speed, 300.0);
  const double p0 = r.column("cushion_pressure").front();  // calm-water equilibrium at t = 0
  for (const char* name : {"heave", "pitch", "cushion_pressure"}) {
    const double early = window(r, name, 100.0, 200.0).pp, late = window(r, name, 200.0, 300.0).pp;
    std::printf("%s pp 100-200 s %.5g, 200-300 s %.5g (ratio %.3f)\n", name, early, late, late / early);
    EXPECT_NEAR(late / early, 1.0, 0.2) << name;
  }
  const Window h = window(r, "heave", 200.0, 300.0), p = window(r, "cushion_pressure", 200.0, 300.0);
  std::printf("mean heave %.3f m, mean pressure / p0 %.3f\n", h.mean, p.mean / p0);
  EXPECT_LT(h.mean, 0.0);
  EXPECT_LT(p.mean, p0);
}

// (b) S0 section 6.2, Table 3, Figs. 9-10 (the only alleviation run S0 quantifies; section 7.4's
// explosion case uses the same constants): 80 kt, H = 5 ft, T = 6 s, head seas, c1 = -1.34 ft s^2,
// c2 = 0. S0: "both the cushion pressure oscillation and the heave excursion are substantially
// reduced". The size expected of this model is its own small-amplitude limit, the linear vent law
// of docs/cushion.md eq. (2.9) in solve(): the time-domain heave reduction must lie within a factor
// of 2 of it (the nonlinear leakage at this amplitude changes it, not its order), and the pressure
// and pitch oscillations must fall too.
TEST(SeedFindings, HeaveAlleviationReducesHeaveAndPressureOscillation) {
  const double speed = 80.0 * kKnot, height = 5.0 * kFt, period = 6.0;
  seakeeping::RaoCase off = ses(), on = ses();
  on.cushion->craft.cells.at(0).vent_control.c1 = kC1;

  double linear[2];
  for (int i = 0; i < 2; ++i) {
    seakeeping::RaoCase c = i == 0 ? off : on;
    c.speeds = {speed};
    c.headings = {kPi};
    c.omegas = {2.0 * kPi / period};
    linear[i] = std::abs(seakeeping::solve(c).conditions.front().motion.motion(2));
  }
  const double linear_reduction = 1.0 - linear[1] / linear[0];

  const auto r_off = head_sea_run(off, height, period, speed, 100.0), r_on = head_sea_run(on, height, period, speed, 100.0);
  double reduction[3];
  const char* names[] = {"heave", "pitch", "cushion_pressure"};
  for (int i = 0; i < 3; ++i) {
    const double a = window(r_off, names[i], 50.0, 100.0).pp, b = window(r_on, names[i], 50.0, 100.0).pp;
    reduction[i] = 1.0 - b / a;
    std::printf("%s pp without %.5g, with vent control %.5g: %.1f %% lower\n", names[i], a, b, 100.0 * reduction[i]);
  }
  std::printf("linear heave RAO %.4f -> %.4f: %.1f %% lower (S0 Table 3: 1.00 -> 0.55 ft, 45 %%)\n", linear[0],
              linear[1], 100.0 * linear_reduction);
  ASSERT_GT(linear_reduction, 0.0);
  EXPECT_GE(reduction[0], 0.5 * linear_reduction);
  EXPECT_LE(reduction[0], 2.0 * linear_reduction);
  EXPECT_GT(reduction[1], 0.0);
  EXPECT_GT(reduction[2], 0.0);
}

}  // namespace
