// Three qualitative findings of Tetra Tech 1977 (seed 000) checked on the nonlinear time-domain model
// with the shipped 2000-ton SES (issue 18 acceptance; docs/seed_findings.md has the runs, the
// numbers and the verdicts).
//  (a) section 6.3, Fig. 17: at 50 kt in head seas, wavelength / cushion length 2.15, "very close
//      to the wave pumping condition of 2", heave and pitch are largest and "diverging". Our model
//      shows the peak there but a bounded, periodic response (finding partly reproduced).
//  (b) sections 6.2 (Table 3, Fig. 10) and 7.4: heave alleviation by the vent law of eq. 50 with
//      c1 = -1.34 ft s^2 reduces the cushion pressure oscillation and the heave excursion.
//  (c) section 7.3: in solitary waves at 50 kt the craft survives every heading at wave height /
//      depth 0.15; at 0.3 only headings 0-90 deg, and head seas only hovering (reproduced).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "seakeep/core/constants.hpp"
#include "seakeep/seakeeping/envelope_criteria.hpp"
#include "seakeep/seakeeping/case_file.hpp"
#include "seakeep/seakeeping/simulation.hpp"
#include "seakeep/seakeeping/solve.hpp"
#include "seakeep/waves/deterministic.hpp"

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

// (c) S0 section 7.3, solitary waves (its eq. 60) of a 2-kt burst in 50 ft and 100 ft of water.
// The crest meets the craft at the relative speed v = c - U cos(mu) along the wave's direction
// (c = sqrt(g d)(1 + h / 2d)); where U cos(mu) >= c the craft outruns a wave from behind and never
// meets it (S0's "outrun the waves"), so those headings are not run: SolitaryField would put the
// crest at G from behind instead. The run starts when the wave at 50 m (the craft's reach) from G
// is below 1 % of h (sech^2 = 0.01 at alpha |s| = 3), 30 s before that reaches the craft, and ends
// 60 s after the crest's 1 % tail has left it.
struct SolitaryOutcome {
  bool met = false;            // U cos(mu) < c: the wave reaches the craft
  bool survival = false;       // a survival criterion (cushion collapse, wet-deck impact) exceeded
  double min_pressure = 0.0;   // Pa, lowest gauge pressure of every cell
  double min_clearance = 0.0;  // m, lowest wet-deck clearance
  double crest_at_g = 0.0;     // largest wave_cg / h: 1 when the crest passed G
  double start_wave = 0.0;     // largest incident elevation / h at bow, G, stern in the first row
};

SolitaryOutcome solitary_run(const seakeeping::SimulationSession& session, double height, double depth,
                             double heading_deg, double speed) {
  const waves::SolitaryWave w(height, depth);
  const double mu = heading_deg * kPi / 180.0, v = w.celerity() - speed * std::cos(mu);
  SolitaryOutcome o;
  o.met = v > 0.0;
  if (!o.met) return o;
  const double reach = (3.0 / w.alpha() + 50.0) / v;
  seakeeping::SimulationRequest q;
  q.wave.kind = seakeeping::WaveTrain::Kind::Solitary;
  q.wave.height = height;
  q.wave.depth = depth;
  q.wave.crest_time = 30.0 + reach;
  q.speed = speed;
  q.heading = mu;
  q.duration = q.wave.crest_time + reach + 60.0;
  q.dt = 0.05;
  q.integrator = "rk4";  // S0 section 5.3's scheme
  q.threads = 1;
  const auto r = session.run(q);

  using seakeeping::EnvelopeQuantity;
  o.min_pressure = std::numeric_limits<double>::infinity();
  for (const auto& name : r.columns) {
    if (name.rfind("cushion_pressure", 0) != 0) continue;
    for (double p : r.column(name)) o.min_pressure = std::min(o.min_pressure, p);
  }
  const auto clearance = r.column("wet_deck_clearance"), wave = r.column("wave_cg");
  o.min_clearance = *std::min_element(clearance.begin(), clearance.end());
  o.crest_at_g = *std::max_element(wave.begin(), wave.end()) / height;
  for (const char* name : {"wave_bow", "wave_cg", "wave_stern"}) o.start_wave = std::max(o.start_wave, r.column(name).front() / height);
  // The survival limits of docs/envelope.md "Criteria" (seed 000 sections 2 and 7.2).
  const auto criteria = seakeeping::default_envelope_criteria();
  o.survival = seakeeping::exceeds(EnvelopeQuantity::CushionCollapse, o.min_pressure,
                                   *criteria[EnvelopeQuantity::CushionCollapse].survival) ||
               seakeeping::exceeds(EnvelopeQuantity::WetDeckImpact, o.min_clearance,
                                   *criteria[EnvelopeQuantity::WetDeckImpact].survival);
  std::printf("h %.3f m d %.2f m heading %5.1f U %5.2f: v %6.2f m/s  min p %7.0f Pa  min clearance %6.2f m  "
              "crest at G %.2f  %s\n",
              height, depth, heading_deg, speed, v, o.min_pressure, o.min_clearance, o.crest_at_g,
              o.survival ? "NOT SURVIVED" : "survived");
  return o;
}

constexpr double kShallow = 50.0 * kFt, kDeeper = 100.0 * kFt;  // S0 section 7.3's charge depths

// S0 section 7.3: "for the cases of lower wave height / water depth ratio (0.14 and 0.15 in Table 8)
// ... the craft is safe to run in any direction". Every heading 0-180 deg at 50 kt in 50 ft of
// water (those the wave reaches are run), head and beam seas in 100 ft, and head seas hovering:
// no survival criterion may be exceeded. The 100-ft head-sea run has the same crest height
// (4.57 m) as the 50-ft, h/d = 0.3 one of the next test, which does not survive: what decides is
// h/d, S0's "rather than the wave height itself" (the same h in deeper water is a longer wave,
// 1/alpha = d sqrt(4d / 3h), met over a longer time).
TEST(SeedFindings, ShallowWaterLowHeightOverDepthSurvivesEveryHeading) {
  const double speed = 50.0 * kKnot, ratio = 0.15;
  const seakeeping::SimulationSession session(ses());  // its set-up is built once per speed
  int met = 0;
  for (int k = 0; k <= 8; ++k) {
    const auto o = solitary_run(session, ratio * kShallow, kShallow, 22.5 * k, speed);
    if (!o.met) continue;
    ++met;
    EXPECT_LT(o.start_wave, 0.01) << 22.5 * k;
    EXPECT_FALSE(o.survival) << "50 ft, heading " << 22.5 * k;
    if (k >= 4) {
      EXPECT_GT(o.crest_at_g, 0.99) << 22.5 * k;  // the crest did pass the craft
    }
  }
  EXPECT_GE(met, 5);  // 67.5 .. 180 deg: U cos(mu) < c = 13.1 m/s
  for (double heading : {90.0, 180.0}) EXPECT_FALSE(solitary_run(session, ratio * kDeeper, kDeeper, heading, speed).survival);
  for (double depth : {kShallow, kDeeper}) EXPECT_FALSE(solitary_run(session, ratio * depth, depth, 180.0, 0.0).survival);
}

// S0 section 7.3: at wave height / depth 0.3 "the operation headings are limited only to stern
// and following waves, or 0 to +-90 deg ... An additional feasible operation for survival ... is to
// head into the waves (180 deg heading) in a hovering mode". In the model the deciding quantity is
// the time the crest takes to pass, 1.76 / (alpha v) above half its height, against the craft's
// pitch period of ~4.3 s (S0 section 6.3). At 50 kt into the waves it is 1.4 s (50 ft) and 2.5 s
// (100 ft): the crest throws the bow up, the keels come out, the cushion vents, and the wet deck
// strikes the crest under the stern, or the calm water behind it as the unsupported craft falls.
// Hovering it is 4.0 s and 5.7 s and the craft contours the crest. At 90 deg and below v <= c and
// the pitch is hardly excited. So: survived at every heading run up to 90 deg and hovering, not
// survived at 112.5-180 deg, in both depths.
TEST(SeedFindings, ShallowWaterHighHeightOverDepthHeadSeasOnlyHovering) {
  const double speed = 50.0 * kKnot, ratio = 0.3;
  const seakeeping::SimulationSession session(ses());  // its set-up is built once per speed
  for (double depth : {kShallow, kDeeper}) {
    for (double heading : {67.5, 90.0, 112.5, 135.0, 157.5, 180.0}) {
      const auto o = solitary_run(session, ratio * depth, depth, heading, speed);
      ASSERT_TRUE(o.met);
      EXPECT_LT(o.start_wave, 0.01);
      EXPECT_EQ(o.survival, heading > 90.0) << depth << " m, heading " << heading;
    }
    const auto hover = solitary_run(session, ratio * depth, depth, 180.0, 0.0);
    EXPECT_GT(hover.crest_at_g, 0.99);
    EXPECT_FALSE(hover.survival) << depth << " m, hovering";
  }
}

}  // namespace
