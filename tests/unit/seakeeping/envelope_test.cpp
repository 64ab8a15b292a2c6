// The explosion-wave envelope study (issue 18): criteria files and their refusals (file, line,
// key), the criteria decisions exactly at their limits, the run matrix order, the arrival times
// against the group-velocity kinematics, and the whole study on an analytic linear model whose
// every response is the maximum wave amplitude of the yield (seed 000 eqs. 53-55) times a fixed
// packet: thread independence, the table's exact numbers, the worst run per yield, the safe
// stand-offs and that a larger yield is never safer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/core/number_format.hpp"
#include "seakeep/seakeeping/envelope.hpp"
#include "seakeep/seakeeping/envelope_criteria.hpp"

namespace sk = seakeep::seakeeping;
namespace sw = seakeep::waves;
using seakeep::core::InputError;
using seakeep::core::kGravity;
using seakeep::core::kPi;
using Q = sk::EnvelopeQuantity;

namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    // where|field|message, the message without the prefix core::InputError composes from the two
    std::string prefix = e.where();
    if (!e.field().empty()) prefix += (prefix.empty() ? "" : ": ") + std::string("field '") + e.field() + "'";
    if (!prefix.empty()) prefix += ": ";
    const std::string what = e.what();
    return e.where() + "|" + e.field() + "|" + (what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
  }
  return "no error";
}

// A result with columns t, heave, pitch, roll, accel_z, cushion_pressure, wet_deck_clearance,
// seal_lift_off and one row per entry of `rows` (each without t; t = 0.5 j).
sk::SimulationResult crafted(const std::vector<std::vector<double>>& rows) {
  sk::SimulationResult r;
  r.columns = {"t", "heave", "pitch", "roll", "accel_z", "cushion_pressure", "wet_deck_clearance", "seal_lift_off"};
  for (std::size_t j = 0; j < rows.size(); ++j) {
    std::vector<double> row = {0.5 * static_cast<double>(j)};
    row.insert(row.end(), rows[j].begin(), rows[j].end());
    r.rows.push_back(row);
  }
  return r;
}

// Limits: heave op 1 / surv 2 m; pitch op 3 deg; roll surv 10 deg; acceleration op 0.4 g;
// collapse surv 0 Pa; wet deck surv 0 m; seals op 0.
sk::EnvelopeCriteria test_criteria() {
  return sk::parse_envelope_criteria(
      "title = \"test\"\n"
      "[heave]\noperability = 1.0\nsurvival = 2.0\n"
      "[roll]\nsurvival_deg = 10\n",
      "test.toml");
}

// Equilibrium row: p0 = 5000 Pa, clearance 1.5 m.
std::vector<double> calm() { return {0.0, 0.0, 0.0, 0.0, 5000.0, 1.5, 0.0}; }

// The analytic linear model. The wave at G is A(W, r0) g(t): A the maximum wave amplitude of
// waves::maximum_wave at the initial stand-off, g a unit packet centred on the meeting time
// r0 / (c - U cos mu) with c = 12 m/s, frequency 0.5 rad/s, width 15 s. Responses (all linear in
// A): heave 0.8 A g, pitch 0.004 A g' [rad], roll 0.03 |sin mu| A g, accel_z = heave'' (closed
// form), cushion pressure 5000 (1 - 1.2 A g) Pa, wet-deck clearance 1.5 - 0.9 A g m, seals off:
// 1 while heave > 0.5 m. So every maximum is proportional to A, and A grows with the yield.
sk::SimulationResult linear_model(const sk::SimulationRequest& q) {
  sw::ExplosionInput in;
  in.yield_kt = q.wave.yield_kt;
  in.water_depth = q.wave.depth;
  const double a = sw::maximum_wave(sw::explosion_source(in), q.wave.range).amplitude;
  const double tc = q.wave.range / (12.0 - q.speed * std::cos(q.heading)), w = 0.5, tau = 15.0;
  sk::SimulationResult r;
  r.columns = {"t", "surge", "sway", "heave", "roll", "pitch", "yaw", "accel_z", "wave_cg", "cushion_pressure",
               "wet_deck_clearance", "seal_lift_off"};
  const auto n = static_cast<std::size_t>(std::floor(q.duration / q.dt + 1e-9)) + 1;
  for (std::size_t j = 0; j < n; ++j) {
    const double t = q.start_time + static_cast<double>(j) * q.dt, s = (t - tc) / tau, e = std::exp(-s * s);
    const double g = e * std::sin(w * (t - tc));
    const double dg = e * (w * std::cos(w * (t - tc)) - 2.0 * s / tau * std::sin(w * (t - tc)));
    // g'' of e sin(w x): e [(4 s^2/tau^2 - 2/tau^2 - w^2) sin - 4 w s/tau cos]
    const double d2g = e * ((4.0 * s * s / (tau * tau) - 2.0 / (tau * tau) - w * w) * std::sin(w * (t - tc)) -
                            4.0 * w * s / tau * std::cos(w * (t - tc)));
    const double heave = 0.8 * a * g;
    r.rows.push_back({t, 0.0, 0.0, heave, 0.03 * std::abs(std::sin(q.heading)) * a * g, 0.004 * a * dg, 0.0, 0.8 * a * d2g,
                      a * g, 5000.0 * (1.0 - 1.2 * a * g), 1.5 - 0.9 * a * g, heave > 0.5 ? 1.0 : 0.0});
  }
  return r;
}

// 3 yields x 3 stand-offs x 3 headings x 2 speeds, deep water, 1 s output step, 240 s runs.
sk::EnvelopeStudy small_study() {
  sk::EnvelopeStudy s;
  s.yields_kt = {0.5, 1.0, 2.0};
  s.ranges = {2286.0, 4572.0, 3048.0};  // 7500, 15000, 10000 ft (seed 000 Table 5), deliberately unsorted
  s.headings = {0.0, 90.0 * kDeg, 180.0 * kDeg};
  s.speeds = {0.0, 25.72222};  // hover and 50 kt
  s.dt = 1.0;
  s.duration = 240.0;
  return s;
}

}  // namespace

TEST(EnvelopeCriteria, DefaultsAreTheCitedValues) {
  // Twice the STANAG 4154 RMS limits (1.5 deg pitch, 4 deg roll, 0.2 g) as single amplitudes;
  // collapse and wet-deck impact at zero as survival, any seal lift-off as operability.
  const sk::EnvelopeCriteria c = sk::default_envelope_criteria();
  EXPECT_FALSE(c[Q::Heave].operability || c[Q::Heave].survival);
  EXPECT_DOUBLE_EQ(*c[Q::Pitch].operability, 3.0 * kDeg);
  EXPECT_DOUBLE_EQ(*c[Q::Roll].operability, 8.0 * kDeg);
  EXPECT_DOUBLE_EQ(*c[Q::VerticalAcceleration].operability, 0.4);
  EXPECT_EQ(*c[Q::CushionCollapse].survival, 0.0);
  EXPECT_EQ(*c[Q::WetDeckImpact].survival, 0.0);
  EXPECT_EQ(*c[Q::SealLiftOff].operability, 0.0);
  EXPECT_FALSE(c[Q::Pitch].survival || c[Q::CushionCollapse].operability || c[Q::SealLiftOff].survival);
  for (const auto& k : c.criteria) EXPECT_FALSE(k.source.empty());
}

TEST(EnvelopeCriteria, FileReplacesNamedCriteriaConvertsUnitsAndSwitchesOff) {
  const sk::EnvelopeCriteria c = sk::parse_envelope_criteria(
      "title = \"t\"\n[pitch]\nsurvival_deg = 6\nsource = \"my rule\"\n[roll]\noperability = 0.1\n"
      "[vertical_acceleration]\noperability_g = 0.3\nsurvival_g = 1.0\n[seal_lift_off]\n",
      "c.toml");
  EXPECT_EQ(c.title, "t");
  EXPECT_FALSE(c[Q::Pitch].operability);  // the table replaces the default 3 deg
  EXPECT_DOUBLE_EQ(*c[Q::Pitch].survival, 6.0 * kDeg);
  EXPECT_EQ(c[Q::Pitch].source, "my rule");
  EXPECT_EQ(*c[Q::Roll].operability, 0.1);
  EXPECT_EQ(c[Q::Roll].source, "c.toml:5");  // no source: the table's file:line
  EXPECT_EQ(*c[Q::VerticalAcceleration].survival, 1.0);
  EXPECT_FALSE(c[Q::SealLiftOff].operability || c[Q::SealLiftOff].survival);  // empty table: off
  EXPECT_EQ(*c[Q::CushionCollapse].survival, 0.0);                             // untouched default
  const sk::EnvelopeCriteria none = sk::parse_envelope_criteria("defaults = false\n[heave]\nsurvival = 3\n", "n.toml");
  for (Q q : sk::kAllEnvelopeQuantities)
    if (q != Q::Heave) {
      EXPECT_FALSE(none[q].operability || none[q].survival) << sk::to_string(q);
    }
  EXPECT_EQ(*none[Q::Heave].survival, 3.0);
}

TEST(EnvelopeCriteria, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of([] { sk::parse_envelope_criteria("[heave]\nsurvivl = 2\n", "c.toml"); }),
            "c.toml:2|heave.survivl|unknown key");
  EXPECT_NE(error_of([] { sk::parse_envelope_criteria("[heave]\noperability = -1\n", "c.toml"); }).find("c.toml:2|heave.operability"),
            std::string::npos);
  EXPECT_NE(error_of([] { sk::parse_envelope_criteria("[roll]\noperability = 0.1\noperability_deg = 5\n", "c.toml"); })
                .find("c.toml:3|roll.operability_deg"),
            std::string::npos);
  EXPECT_NE(error_of([] { sk::parse_envelope_criteria("[vertical_acceleration]\noperability = 3\n", "c.toml"); })
                .find("c.toml:2|vertical_acceleration.operability|give the acceleration limit in g"),
            std::string::npos);
  EXPECT_NE(error_of([] { sk::parse_envelope_criteria("[heave]\noperability = 2\nsurvival = 1\n", "c.toml"); })
                .find("c.toml:1|heave.survival|the survival limit 1 is stricter"),
            std::string::npos);
  // minima: a survival pressure above the operability one is the stricter
  EXPECT_NE(error_of([] { sk::parse_envelope_criteria("[cushion_collapse]\noperability = 100\nsurvival = 200\n", "c.toml"); })
                .find("cushion_collapse.survival"),
            std::string::npos);
  EXPECT_NE(error_of([] { sk::parse_envelope_criteria("[seal_lift_off]\noperability = 0.5\n", "c.toml"); })
                .find("c.toml:2|seal_lift_off.operability"),
            std::string::npos);
  EXPECT_NE(error_of([] { sk::parse_envelope_criteria("[heave\n", "c.toml"); }).find("c.toml:1||TOML syntax"), std::string::npos);
  EXPECT_NE(error_of([] { sk::parse_envelope_criteria("heave = 1\n", "c.toml"); }).find("c.toml:1|heave|must be a table"),
            std::string::npos);
  EXPECT_NE(error_of([] { sk::parse_envelope_criteria("surge = 1\n", "c.toml"); }).find("c.toml:1|surge|unknown key"),
            std::string::npos);
  EXPECT_NE(error_of([] { sk::read_envelope_criteria("/nonexistent/c.toml"); }).find("/nonexistent/c.toml||cannot be read"),
            std::string::npos);
}

TEST(EnvelopeCriteria, DecisionsAtTheLimits) {
  // The rules of docs/envelope.md: maxima exceed when > limit; collapse when p <= limit; impact
  // when clearance < limit. Exactly at a maximum's limit is within it.
  const double up = std::nextafter(1.0, 2.0), down = std::nextafter(0.0, -1.0);
  EXPECT_FALSE(sk::exceeds(Q::Heave, 1.0, 1.0));
  EXPECT_TRUE(sk::exceeds(Q::Heave, up, 1.0));
  EXPECT_TRUE(sk::exceeds(Q::CushionCollapse, 0.0, 0.0));
  EXPECT_FALSE(sk::exceeds(Q::CushionCollapse, std::nextafter(0.0, 1.0), 0.0));
  EXPECT_FALSE(sk::exceeds(Q::WetDeckImpact, 0.0, 0.0));
  EXPECT_TRUE(sk::exceeds(Q::WetDeckImpact, down, 0.0));
  EXPECT_FALSE(sk::exceeds(Q::SealLiftOff, 0.0, 0.0));
  EXPECT_TRUE(sk::exceeds(Q::SealLiftOff, 1.0, 0.0));
  EXPECT_FALSE(sk::exceeds(Q::Heave, kNaN, 1.0));
}

TEST(EnvelopeAssessment, VerdictAndDecidingCriterionOnCraftedHistories) {
  const sk::EnvelopeCriteria c = test_criteria();
  auto row = [](double heave, double pitch, double p, double clearance, double seals) {
    return std::vector<double>{heave, pitch, 0.0, 0.0, p, clearance, seals};
  };
  // Heave exactly at its operability limit, pitch exactly 3 deg: safe.
  auto a = sk::assess_run(crafted({calm(), row(-1.0, 3.0 * kDeg, 10.0, 0.0, 0.0), calm()}), c);
  EXPECT_EQ(a.verdict, sk::Verdict::Safe);
  EXPECT_FALSE(a.deciding);
  EXPECT_DOUBLE_EQ(a.measures[0], 1.0);
  EXPECT_DOUBLE_EQ(a.measures[1], 3.0 * kDeg);
  EXPECT_EQ(a.measures[4], 10.0);
  EXPECT_EQ(a.measures[5], 0.0);
  EXPECT_DOUBLE_EQ(a.operability_utilisation, 1.0);  // heave 1/1, pitch 3/3 deg
  // survival: heave 1/2; collapse (5000 - 10)/(5000 - 0); impact (1.5 - 0)/1.5 = 1
  EXPECT_DOUBLE_EQ(a.survival_utilisation, 1.0);
  // Just beyond: pitch at t = 0.5 s, heave at t = 1 s: pitch decides (first in time).
  a = sk::assess_run(crafted({calm(), row(0.0, std::nextafter(3.0 * kDeg, 1.0), 4000.0, 1.0, 0.0),
                              row(std::nextafter(1.0, 2.0), 0.0, 4000.0, 1.0, 0.0)}),
                     c);
  EXPECT_EQ(a.verdict, sk::Verdict::OperabilityExceeded);
  EXPECT_EQ(a.deciding, Q::Pitch);
  EXPECT_EQ(a.decided_at, 0.5);
  EXPECT_EQ(a.operability_time[0], 1.0);
  // The same row: ties go to the criteria order (heave before pitch).
  a = sk::assess_run(crafted({calm(), row(1.5, 0.1, 4000.0, 1.0, 0.0)}), c);
  EXPECT_EQ(a.deciding, Q::Heave);
  // Survival overrides an earlier operability exceedance: seal off at 0.5 s, collapse (p = 0) at 1 s.
  a = sk::assess_run(crafted({calm(), row(0.0, 0.0, 4000.0, 1.0, 1.0), row(0.0, 0.0, 0.0, 1.0, 0.0)}), c);
  EXPECT_EQ(a.verdict, sk::Verdict::SurvivalExceeded);
  EXPECT_EQ(a.deciding, Q::CushionCollapse);
  EXPECT_EQ(a.decided_at, 1.0);
  EXPECT_EQ(a.operability_time[6], 0.5);
  EXPECT_DOUBLE_EQ(a.survival_utilisation, 1.0);  // (5000 - 0)/(5000 - 0)
  // Wet deck exactly at 0 is not an impact; just below is.
  a = sk::assess_run(crafted({calm(), row(0.0, 0.0, 4000.0, std::nextafter(0.0, -1.0), 0.0)}), c);
  EXPECT_EQ(a.deciding, Q::WetDeckImpact);
  // Negative heave counts by its magnitude: -2 is within 2 m, beyond is survival.
  a = sk::assess_run(crafted({calm(), row(-2.0, 0.0, 4000.0, 1.0, 0.0)}), c);
  EXPECT_EQ(a.verdict, sk::Verdict::OperabilityExceeded);
  a = sk::assess_run(crafted({calm(), row(std::nextafter(-2.0, -3.0), 0.0, 4000.0, 1.0, 0.0)}), c);
  EXPECT_EQ(a.verdict, sk::Verdict::SurvivalExceeded);
  EXPECT_EQ(a.deciding, Q::Heave);
  // A diverged run (NaN) breaks every limit of its column at once.
  a = sk::assess_run(crafted({calm(), row(kNaN, 0.0, 4000.0, 1.0, 0.0)}), c);
  EXPECT_EQ(a.verdict, sk::Verdict::SurvivalExceeded);
  EXPECT_TRUE(std::isinf(a.measures[0]));
}

TEST(EnvelopeAssessment, MissingColumnsAreReportedNotGuessed) {
  // A monohull result without cushion columns: collapse / impact / seals unavailable (NaN) and
  // named in the warnings; acceleration in g.
  sk::SimulationResult r;
  r.columns = {"t", "heave", "pitch", "roll", "accel_z"};
  r.rows = {{0.0, 0.0, 0.0, 0.0, 0.0}, {1.0, 0.1, 0.0, 0.0, -0.5 * kGravity}};
  const auto a = sk::assess_run(r, sk::default_envelope_criteria());
  EXPECT_DOUBLE_EQ(a.measures[3], 0.5);
  EXPECT_TRUE(std::isnan(a.measures[4]) && std::isnan(a.measures[5]) && std::isnan(a.measures[6]));
  EXPECT_EQ(a.verdict, sk::Verdict::OperabilityExceeded);  // 0.5 g > 0.4 g
  EXPECT_EQ(a.deciding, Q::VerticalAcceleration);
  EXPECT_EQ(a.warnings.size(), 3u);
  EXPECT_TRUE(std::isnan(a.survival_utilisation));
}

TEST(EnvelopeStudy, MatrixOrderAndOptionErrors) {
  sk::EnvelopeStudy s;
  s.yields_kt = {1.0, 2.0};
  s.ranges = {3000.0, 2000.0, 1000.0};
  s.headings = {0.0, kPi};
  s.speeds = {0.0, 10.0};
  const auto m = sk::envelope_matrix(s);
  ASSERT_EQ(m.size(), 24u);
  for (std::size_t i = 0; i < m.size(); ++i) {  // yield outermost, speed innermost, as given
    EXPECT_EQ(m[i].yield_kt, s.yields_kt[i / 12]);
    EXPECT_EQ(m[i].range, s.ranges[(i / 4) % 3]);
    EXPECT_EQ(m[i].heading, s.headings[(i / 2) % 2]);
    EXPECT_EQ(m[i].speed, s.speeds[i % 2]);
  }
  EXPECT_NO_THROW(s.validate());
  auto with = [&](const std::function<void(sk::EnvelopeStudy&)>& change) {
    sk::EnvelopeStudy t = s;
    change(t);
    return error_of([&] { t.validate(); });
  };
  EXPECT_EQ(with([](auto& t) { t.yields_kt = {1.0, -0.5}; }).substr(0, 18), "--yields|yield_kt|");
  EXPECT_EQ(with([](auto& t) { t.yields_kt.clear(); }).substr(0, 18), "--yields|yield_kt|");
  EXPECT_EQ(with([](auto& t) { t.ranges = {0.0}; }).substr(0, 15), "--ranges|range|");
  EXPECT_EQ(with([](auto& t) { t.headings.clear(); }).substr(0, 19), "--headings|heading|");
  EXPECT_EQ(with([](auto& t) { t.speeds = {-1.0}; }).substr(0, 15), "--speeds|speed|");
  EXPECT_EQ(with([](auto& t) { t.dt = 0.0; }).substr(0, 8), "--dt|dt|");
  EXPECT_EQ(with([](auto& t) { t.duration = 0.01; }).substr(0, 22), "--duration|duration|mu");
  EXPECT_EQ(with([](auto& t) { t.burst_depth = 5.0; }).substr(0, 27), "--burst-depth|burst_depth|m");
  EXPECT_EQ(with([](auto& t) { t.depth = -3.0; }).substr(0, 14), "--depth|depth|");
}

TEST(EnvelopeStudy, ArrivalTimesFollowTheGroupVelocity) {
  // 1 kt at 7,500 ft, deep water (seed 000 section 6.4, Table 7: maximum wave 6.73 ft, 15.61 s).
  sk::EnvelopeStudy s;
  s.yields_kt = {1.0};
  s.ranges = {2286.0};
  s.headings = {kPi};
  const sk::EnvelopePoint hover{1.0, 2286.0, kPi, 0.0}, head{1.0, 2286.0, kPi, 25.72222}, away{1.0, 2286.0, 0.0, 25.72222};
  const auto t0 = sk::explosion_timing(s, hover);
  // within the 1 % to which tests/validation/explosion_tables_test.cpp reproduces Table 7
  EXPECT_NEAR(t0.wave.height / 0.3048, 6.73, 0.0673);
  EXPECT_NEAR(t0.wave.period, 15.61, 0.1561);
  // r0 / c_g(k_max) when hovering, c_g = g / (2 omega) in deep water
  EXPECT_DOUBLE_EQ(t0.peak, 2286.0 / t0.wave.group_velocity);
  EXPECT_NEAR(t0.wave.group_velocity, kGravity * t0.wave.period / (4.0 * kPi), 1e-9);
  EXPECT_LT(t0.front, t0.peak);
  EXPECT_LT(t0.peak, t0.end);
  // The end is the second zero of J3 (kR0 = 9.761023): c_g ratio sqrt(4.20119 / 9.761023) in deep water.
  EXPECT_NEAR(t0.end / t0.peak, std::sqrt(9.761023 / 4.201189), 1e-5);
  EXPECT_DOUBLE_EQ(t0.duration, t0.end + 3.0 * t0.wave.period);
  // Head seas at 50 kt: the craft closes at U, r0 / (c_g + U).
  const auto th = sk::explosion_timing(s, head);
  EXPECT_DOUBLE_EQ(th.recession_speed, -25.72222);
  EXPECT_NEAR(th.peak, 2286.0 / (t0.wave.group_velocity + 25.72222), 1e-9);
  // Following at 50 kt = 25.7 m/s outruns c_g = 12.2 m/s (seed 000 section 7.6): never met; the
  // hovering craft's duration.
  const auto ta = sk::explosion_timing(s, away);
  EXPECT_TRUE(std::isinf(ta.peak) && std::isinf(ta.end));
  EXPECT_NEAR(ta.duration, t0.duration, 1e-9);
  const auto q = sk::envelope_request(s, head, 7.0, 123.0);
  EXPECT_EQ(q.wave.kind, sk::WaveTrain::Kind::Explosion);
  EXPECT_EQ(q.wave.yield_kt, 1.0);
  EXPECT_EQ(q.wave.range, 2286.0);
  EXPECT_EQ(q.start_time, 7.0);
  EXPECT_EQ(q.duration, 123.0);
  EXPECT_EQ(q.heading, kPi);
  EXPECT_EQ(q.speed, 25.72222);
}

TEST(EnvelopeStudy, AnalyticModelTableWorstRunsAndThreadIndependence) {
  const sk::EnvelopeStudy base = small_study();
  const sk::EnvelopeCriteria c = test_criteria();
  sk::EnvelopeStudy one = base, three = base;
  one.threads = 1;
  three.threads = 3;
  const sk::EnvelopeResult r1 = sk::run_envelope(one, c, linear_model);
  const sk::EnvelopeResult r3 = sk::run_envelope(three, c, linear_model);
  // Thread independence: the same bytes.
  EXPECT_EQ(sk::envelope_csv(r1), sk::envelope_csv(r3));
  EXPECT_EQ(sk::envelope_summary_json(r1, "m"), sk::envelope_summary_json(r3, "m"));
  ASSERT_EQ(r1.worst, r3.worst);
  for (std::size_t y = 0; y < r1.worst.size(); ++y) EXPECT_EQ(r1.worst_history[y].rows, r3.worst_history[y].rows);

  // The table: one row per run in matrix order, measures recomputed here from the model.
  std::istringstream csv(sk::envelope_csv(r1));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line[0], '#');
  std::getline(csv, line);
  EXPECT_EQ(line,
            "yield_kt,range_m,heading_deg,speed_m_s,start_s,duration_s,heave_max_m,pitch_max_deg,roll_max_deg,"
            "vertical_acceleration_max_g,cushion_pressure_min_pa,wet_deck_clearance_min_m,seal_lift_off_max,"
            "survival_utilisation,operability_utilisation,verdict,deciding_criterion,decided_at_s");
  const auto matrix = sk::envelope_matrix(base);
  ASSERT_EQ(r1.runs.size(), 54u);
  std::set<sk::Verdict> seen;
  for (std::size_t i = 0; i < matrix.size(); ++i) {
    const sk::EnvelopeRun& run = r1.runs[i];
    EXPECT_EQ(run.point.yield_kt, matrix[i].yield_kt);
    EXPECT_EQ(run.point.range, matrix[i].range);
    const sk::SimulationResult m = linear_model(sk::envelope_request(base, matrix[i], 0.0, 240.0));
    double heave = 0.0, p = 1e300;
    for (const auto& row : m.rows) {
      heave = std::max(heave, std::abs(row[3]));
      p = std::min(p, row[9]);
    }
    EXPECT_EQ(run.assessment.measures[0], heave);
    EXPECT_EQ(run.assessment.measures[4], p);
    EXPECT_EQ(run.start, 0.0);  // a given --duration starts at the burst
    EXPECT_EQ(run.duration, 240.0);
    seen.insert(run.assessment.verdict);
    std::getline(csv, line);
    std::string expected = seakeep::core::csv_number(matrix[i].yield_kt) + "," + seakeep::core::csv_number(matrix[i].range) + ",";
    EXPECT_EQ(line.substr(0, expected.size()), expected);
    EXPECT_NE(line.find(std::string(",") + sk::to_string(run.assessment.verdict) + ","), std::string::npos);
  }
  // The model spans all three verdicts, so the checks below can fail.
  EXPECT_EQ(seen.size(), 3u);

  // Worst run per yield: no run of that yield is more severe; its histories are its own.
  const std::size_t per_yield = matrix.size() / base.yields_kt.size();
  for (std::size_t y = 0; y < base.yields_kt.size(); ++y) {
    const auto& w = r1.runs[r1.worst[y]].assessment;
    EXPECT_EQ(r1.worst[y] / per_yield, y);
    for (std::size_t i = y * per_yield; i < (y + 1) * per_yield; ++i) {
      const auto& a = r1.runs[i].assessment;
      EXPECT_LE(static_cast<int>(a.verdict), static_cast<int>(w.verdict));
      if (a.verdict == w.verdict) {
        EXPECT_LE(a.survival_utilisation, w.survival_utilisation);
      }
    }
    EXPECT_EQ(r1.worst_history[y].rows, linear_model(sk::envelope_request(base, r1.runs[r1.worst[y]].point, 0.0, 240.0)).rows);
  }

  // A larger yield at the same stand-off, heading and speed is never safer (the model is linear in
  // the wave amplitude, which grows with the yield as W^0.54: seed 000 Fig. 4 / eq. 55).
  for (std::size_t i = 0; i + per_yield < matrix.size(); ++i) {
      EXPECT_LE(static_cast<int>(r1.runs[i].assessment.verdict), static_cast<int>(r1.runs[i + per_yield].assessment.verdict)) << i;
      for (std::size_t k : {0u, 1u, 2u, 3u}) EXPECT_LE(r1.runs[i].assessment.measures[k], r1.runs[i + per_yield].assessment.measures[k]);
      EXPECT_GE(r1.runs[i].assessment.measures[4], r1.runs[i + per_yield].assessment.measures[4]);
    }

  // Safe stand-offs: every computed stand-off from the safe one out is safe at the level, the next
  // smaller one is not (ranges 2286 < 3048 < 4572).
  ASSERT_EQ(r1.safe_stand_offs.size(), 18u);
  std::set<double> survival_values, operability_values;  // the cases differ, so the checks can fail
  for (const auto& so : r1.safe_stand_offs) {
    survival_values.insert(so.survival);
    operability_values.insert(so.operability);
  }
  EXPECT_GE(survival_values.size(), 2u);
  EXPECT_GE(operability_values.size(), 2u);
  const std::vector<double> sorted = {2286.0, 3048.0, 4572.0};
  std::size_t k = 0;
  for (std::size_t y = 0; y < 3; ++y)
    for (std::size_t h = 0; h < 3; ++h)
      for (std::size_t u = 0; u < 2; ++u, ++k) {
        const sk::SafeStandOff& so = r1.safe_stand_offs[k];
        EXPECT_EQ(so.heading, base.headings[h]);
        auto verdict_at = [&](double range) {
          for (const auto& run : r1.runs)
            if (run.point.yield_kt == base.yields_kt[y] && run.point.range == range && run.point.heading == base.headings[h] &&
                run.point.speed == base.speeds[u])
              return run.assessment.verdict;
          return sk::Verdict::SurvivalExceeded;
        };
        for (double range : sorted) {
          if (range >= so.survival) {
            EXPECT_NE(verdict_at(range), sk::Verdict::SurvivalExceeded);
          }
          if (range >= so.operability) {
            EXPECT_EQ(verdict_at(range), sk::Verdict::Safe);
          }
        }
        for (std::size_t j = 1; j < 3; ++j) {
          if (so.survival == sorted[j]) {
            EXPECT_EQ(verdict_at(sorted[j - 1]), sk::Verdict::SurvivalExceeded);
          }
          if (so.operability == sorted[j]) {
            EXPECT_NE(verdict_at(sorted[j - 1]), sk::Verdict::Safe);
          }
        }
        EXPECT_LE(so.survival, so.operability);
      }

  // summary.json: verdict counts add up to the runs.
  const auto j = nlohmann::json::parse(sk::envelope_summary_json(r1, "m"));
  EXPECT_EQ(j["verdicts"]["safe"].get<int>() + j["verdicts"]["operability_exceeded"].get<int>() +
                j["verdicts"]["survival_exceeded"].get<int>(),
            54);
  EXPECT_EQ(j["matrix"]["runs"].get<int>(), 54);
  EXPECT_EQ(j["yields"].size(), 3u);
  EXPECT_EQ(j["criteria"][0]["operability"].get<double>(), 1.0);
}

TEST(EnvelopeStudy, SimulatorErrorsPropagate) {
  sk::EnvelopeStudy s = small_study();
  s.threads = 2;
  const sk::Simulator failing = [](const sk::SimulationRequest& q) -> sk::SimulationResult {
    if (q.wave.yield_kt == 1.0) throw InputError("case.toml", "cushion", "no cushion");
    return linear_model(q);
  };
  EXPECT_EQ(error_of([&] { sk::run_envelope(s, test_criteria(), failing); }), "case.toml|cushion|no cushion");
}

TEST(EnvelopeCriteria, FuzzCorpusAndExampleParseOrRefuseCleanly) {
  // Every corpus file (fuzz/corpus/envelope_criteria) is accepted or refused with an InputError;
  // the shipped example reproduces the defaults' motion limits.
  const std::filesystem::path corpus = std::filesystem::path(SEAKEEP_EXAMPLES_DIR) / ".." / "fuzz" / "corpus" / "envelope_criteria";
  int accepted = 0, refused = 0;
  for (const auto& e : std::filesystem::directory_iterator(corpus)) {
    std::ifstream in(e.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    try {
      sk::parse_envelope_criteria(text, e.path().string());
      ++accepted;
    } catch (const InputError&) {
      ++refused;
    }
  }
  EXPECT_GE(accepted, 3);
  EXPECT_GE(refused, 8);
  const auto example = sk::read_envelope_criteria(std::string(SEAKEEP_EXAMPLES_DIR) + "/ses2000/envelope_criteria.toml");
  const auto defaults = sk::default_envelope_criteria();
  for (Q q : sk::kAllEnvelopeQuantities) {
    EXPECT_EQ(example[q].operability, defaults[q].operability) << sk::to_string(q);
    EXPECT_EQ(example[q].survival, defaults[q].survival) << sk::to_string(q);
  }
}
