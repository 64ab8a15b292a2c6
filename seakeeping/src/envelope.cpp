#include "seakeep/seakeeping/envelope.hpp"

#include <algorithm>
#include <boost/math/special_functions/bessel.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <mutex>
#include <tuple>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/core/parallel.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::seakeeping {

using core::InputError;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// J3(x) = 0.1 J3(x_max) on (0, x_max): the front of the leading packet (in units of 1/R0).
double front_argument() {
  static const double x = [] {
    const double xm = waves::j3_first_maximum_argument(), target = 0.1 * waves::j3_first_maximum_value();
    const auto f = [&](double v) { return boost::math::cyl_bessel_j(3, v) - target; };
    boost::math::tools::eps_tolerance<double> tol(50);
    const auto [lo, hi] = boost::math::tools::bisect(f, 0.1, xm, tol);
    return 0.5 * (lo + hi);
  }();
  return x;
}
// Second zero of J3: the end of the packet's second lobe.
double end_argument() {
  static const double x = boost::math::cyl_bessel_j_zero(3.0, 2);
  return x;
}

// Time at which a craft receding at v from a burst at r0 meets group velocity c (r0 + v t = c t).
double meeting_time(double r0, double c, double v) { return c > v ? r0 / (c - v) : kInf; }

void check_list(const std::vector<double>& values, const char* option, const char* field, bool strictly_positive) {
  if (values.empty()) throw InputError(option, field, "give at least one value");
  for (double v : values) {
    core::check::finite(v, field, option);
    if (strictly_positive) core::check::positive(v, field, option);
  }
}

// Columns of a result by name.
std::optional<std::size_t> column_index(const SimulationResult& r, const std::string& name) {
  for (std::size_t i = 0; i < r.columns.size(); ++i)
    if (r.columns[i] == name) return i;
  return std::nullopt;
}

// The columns feeding a criterion: cushion collapse takes every cell's pressure.
std::vector<std::size_t> criterion_columns(const SimulationResult& r, EnvelopeQuantity q) {
  std::vector<std::size_t> out;
  auto one = [&](const char* name) {
    if (const auto i = column_index(r, name)) out.push_back(*i);
  };
  switch (q) {
    case EnvelopeQuantity::Heave: one("heave"); break;
    case EnvelopeQuantity::Pitch: one("pitch"); break;
    case EnvelopeQuantity::Roll: one("roll"); break;
    case EnvelopeQuantity::VerticalAcceleration: one("accel_z"); break;
    case EnvelopeQuantity::CushionCollapse:
      for (std::size_t i = 0; i < r.columns.size(); ++i) {
        const std::string& c = r.columns[i];
        if (c == "cushion_pressure" || (c.rfind("cushion_pressure_", 0) == 0 && c.size() > 17 &&
                                        c.find_first_not_of("0123456789", 17) == std::string::npos))
          out.push_back(i);
      }
      break;
    case EnvelopeQuantity::WetDeckImpact: one("wet_deck_clearance"); break;
    case EnvelopeQuantity::SealLiftOff: one("seal_lift_off"); break;
  }
  return out;
}

const char* column_name(EnvelopeQuantity q) {
  switch (q) {
    case EnvelopeQuantity::Heave: return "heave";
    case EnvelopeQuantity::Pitch: return "pitch";
    case EnvelopeQuantity::Roll: return "roll";
    case EnvelopeQuantity::VerticalAcceleration: return "accel_z";
    case EnvelopeQuantity::CushionCollapse: return "cushion_pressure";
    case EnvelopeQuantity::WetDeckImpact: return "wet_deck_clearance";
    case EnvelopeQuantity::SealLiftOff: return "seal_lift_off";
  }
  return "?";
}

// Fraction of `limit` used by `measure` (`reference`: the first sample, for minima).
double utilisation(EnvelopeQuantity q, double measure, double limit, double reference) {
  if (std::isnan(measure)) return kNaN;
  if (is_minimum(q)) {
    if (!(reference > limit)) return kInf;
    return (reference - measure) / (reference - limit);
  }
  if (q == EnvelopeQuantity::SealLiftOff || !(limit > 0.0)) return kNaN;  // a count against 0: no ratio
  return measure / limit;
}

double nan_max(double a, double b) { return std::isnan(a) ? b : std::isnan(b) ? a : std::max(a, b); }

// Orders runs by severity; larger is worse. NaN utilisations rank below every number.
std::tuple<int, double, double> severity(const RunAssessment& a) {
  auto key = [](double u) { return std::isnan(u) ? -kInf : u; };
  return {static_cast<int>(a.verdict), key(a.survival_utilisation), key(a.operability_utilisation)};
}

}  // namespace

void EnvelopeStudy::validate() const {
  check_list(yields_kt, "--yields", "yield_kt", true);
  check_list(ranges, "--ranges", "range", true);
  check_list(headings, "--headings", "heading", false);
  check_list(speeds, "--speeds", "speed", false);
  for (double u : speeds) core::check::non_negative(u, "speed", "--speeds");
  if (!(depth > 0.0)) throw InputError("--depth", "depth", "must be > 0 (or omitted: deep water)");
  if (burst_depth) {
    core::check::finite(*burst_depth, "burst_depth", "--burst-depth");
    if (!(*burst_depth < 0.0)) throw InputError("--burst-depth", "burst_depth", "must be < 0 (below the surface, z up)");
  }
  core::check::positive(dt, "dt", "--dt");
  if (duration) {
    core::check::finite(*duration, "duration", "--duration");
    if (!(*duration > dt)) throw InputError("--duration", "duration", "must exceed the step dt");
  }
  core::check::non_negative(startup, "startup", "envelope");
  core::check::positive(max_duration, "max_duration", "--max-duration");
  if (threads < 0) throw InputError("--threads", "threads", "must be >= 0");
}

std::vector<EnvelopePoint> envelope_matrix(const EnvelopeStudy& s) {
  std::vector<EnvelopePoint> out;
  out.reserve(s.yields_kt.size() * s.ranges.size() * s.headings.size() * s.speeds.size());
  for (double w : s.yields_kt)
    for (double r : s.ranges)
      for (double mu : s.headings)
        for (double u : s.speeds) out.push_back({w, r, mu, u});
  return out;
}

ExplosionTiming explosion_timing(const EnvelopeStudy& s, const EnvelopePoint& p) {
  waves::ExplosionInput in;
  in.yield_kt = p.yield_kt;
  in.water_depth = s.depth;
  in.burst_depth = s.burst_depth;
  const waves::ExplosionSource source = waves::explosion_source(in);
  ExplosionTiming t;
  t.wave = waves::maximum_wave(source, p.range);
  t.recession_speed = p.speed * std::cos(p.heading);
  const double r0 = p.range, v = t.recession_speed;
  if (std::isnan(t.wave.period)) {  // shallow water: one solitary wave at its celerity
    t.front = t.peak = t.end = meeting_time(r0, t.wave.celerity, v);
    t.duration = 1.5 * (std::isfinite(t.peak) ? t.peak : r0 / t.wave.celerity);
    return t;
  }
  const double radius = source.crater.radius;
  const double c_front = core::group_velocity(front_argument() / radius, s.depth);
  const double c_end = core::group_velocity(end_argument() / radius, s.depth);
  t.front = meeting_time(r0, c_front, v);
  t.peak = meeting_time(r0, t.wave.group_velocity, v);
  t.end = meeting_time(r0, c_end, v);
  t.duration = (std::isfinite(t.end) ? t.end : r0 / c_end) + 3.0 * t.wave.period;
  return t;
}

SimulationRequest envelope_request(const EnvelopeStudy& s, const EnvelopePoint& p, double start, double duration) {
  SimulationRequest r;
  r.wave.kind = WaveTrain::Kind::Explosion;
  r.wave.yield_kt = p.yield_kt;
  r.wave.range = p.range;
  r.wave.depth = s.depth;
  r.wave.burst_depth = s.burst_depth;
  r.speed = p.speed;
  r.heading = p.heading;
  r.start_time = start;
  r.duration = duration;
  r.dt = s.dt;
  r.integrator = s.integrator;
  r.threads = 1;  // the study is parallel over runs
  return r;
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Safe: return "safe";
    case Verdict::OperabilityExceeded: return "operability_exceeded";
    case Verdict::SurvivalExceeded: return "survival_exceeded";
  }
  return "?";
}

RunAssessment assess_run(const SimulationResult& r, const EnvelopeCriteria& criteria) {
  RunAssessment a;
  a.measures.fill(kNaN);
  a.operability_time.fill(kNaN);
  a.survival_time.fill(kNaN);
  const auto t_col = column_index(r, "t");
  for (EnvelopeQuantity q : kAllEnvelopeQuantities) {
    const std::size_t i = static_cast<std::size_t>(q);
    const EnvelopeCriterion& c = criteria[q];
    const std::vector<std::size_t> cols = criterion_columns(r, q);
    if (cols.empty() || r.rows.empty()) {
      if (c.operability || c.survival)
        a.warnings.push_back(std::string("criterion ") + to_string(q) + " not applied: the simulation has no column " +
                             column_name(q));
      continue;
    }
    const bool minimum = is_minimum(q);
    const double scale = q == EnvelopeQuantity::VerticalAcceleration ? 1.0 / core::kGravity : 1.0;
    double measure = minimum ? kInf : -kInf, reference = kNaN;
    for (std::size_t j = 0; j < r.rows.size(); ++j) {
      const std::vector<double>& row = r.rows[j];
      double x = minimum ? kInf : -kInf;
      for (std::size_t col : cols) {
        if (col >= row.size()) throw InputError("simulation", column_name(q), "row " + std::to_string(j + 1) + " is short");
        double v = row[col] * scale;
        if (!std::isfinite(v)) v = minimum ? -kInf : kInf;  // a diverged run breaks every limit
        x = minimum ? std::min(x, v) : std::max(x, minimum ? v : std::abs(v));
      }
      if (j == 0) reference = x;
      measure = minimum ? std::min(measure, x) : std::max(measure, x);
      const double t = t_col && *t_col < row.size() ? row[*t_col] : static_cast<double>(j);
      if (c.operability && std::isnan(a.operability_time[i]) && exceeds(q, x, *c.operability)) a.operability_time[i] = t;
      if (c.survival && std::isnan(a.survival_time[i]) && exceeds(q, x, *c.survival)) a.survival_time[i] = t;
    }
    a.measures[i] = measure;
    if (c.survival) a.survival_utilisation = nan_max(a.survival_utilisation, utilisation(q, measure, *c.survival, reference));
    if (c.operability)
      a.operability_utilisation = nan_max(a.operability_utilisation, utilisation(q, measure, *c.operability, reference));
  }
  // The verdict: the worst level exceeded, decided by the first criterion of that level in time.
  for (const auto& [level, times] : {std::pair{Verdict::SurvivalExceeded, &a.survival_time},
                                     std::pair{Verdict::OperabilityExceeded, &a.operability_time}}) {
    for (EnvelopeQuantity q : kAllEnvelopeQuantities) {
      const double t = (*times)[static_cast<std::size_t>(q)];
      if (!std::isnan(t) && (!a.deciding || t < a.decided_at)) {
        a.deciding = q;
        a.decided_at = t;
      }
    }
    if (a.deciding) {
      a.verdict = level;
      break;
    }
  }
  return a;
}

EnvelopeResult run_envelope(const EnvelopeStudy& study, const EnvelopeCriteria& criteria, const Simulator& simulator,
                            const std::function<void(std::size_t, std::size_t)>& progress) {
  study.validate();
  if (!simulator) throw InputError("envelope", "simulator", "no simulator");
  EnvelopeResult out;
  out.study = study;
  out.criteria = criteria;
  const std::vector<EnvelopePoint> matrix = envelope_matrix(study);
  out.runs.resize(matrix.size());
  const std::size_t per_yield = matrix.size() / study.yields_kt.size();
  out.worst.assign(study.yields_kt.size(), 0);
  out.worst_history.assign(study.yields_kt.size(), {});
  std::vector<bool> have(study.yields_kt.size(), false);
  std::mutex worst_mutex;
  core::parallel_for(
      matrix.size(), study.threads,
      [&](std::size_t i, int) {
        EnvelopeRun& run = out.runs[i];
        run.point = matrix[i];
        run.timing = explosion_timing(study, run.point);
        // Before the front the craft lies at rest in waves below a tenth of the packet's: the run
        // starts a start-up before it (or before the end, when the front never catches the craft).
        run.start = study.duration ? 0.0
                                   : std::max(0.0, std::min(run.timing.front, run.timing.duration) - study.startup);
        run.duration = study.duration ? *study.duration : run.timing.duration - run.start;
        if (!study.duration && run.duration > study.max_duration) {
          run.duration = study.max_duration;
          run.warnings.push_back("the run is capped at " + core::check::number(study.max_duration) +
                                 " s of simulated time (--max-duration); the packet's end is met at " +
                                 core::check::number(run.timing.end) + " s");
        }
        run.warnings = run.timing.wave.warnings;
        if (run.start == 0.0 && run.timing.front < study.startup)
          run.warnings.push_back("the leading waves arrive at " + core::check::number(run.timing.front) +
                                 " s, within the start-up of " + core::check::number(study.startup) + " s");
        if (std::isfinite(run.timing.end) && run.timing.end > run.start + run.duration)
          run.warnings.push_back("the run ends before the leading packet has passed (" + core::check::number(run.timing.end) + " s)");
        SimulationResult result = simulator(envelope_request(study, run.point, run.start, run.duration));
        run.assessment = assess_run(result, criteria);
        run.warnings.insert(run.warnings.end(), result.warnings.begin(), result.warnings.end());
        const std::size_t y = i / per_yield;
        std::lock_guard<std::mutex> lock(worst_mutex);
        // Worse wins; on equal severity the earlier run (the order is a total one: the same for any thread count).
        const std::size_t w = out.worst[y];
        if (!have[y] || severity(run.assessment) > severity(out.runs[w].assessment) ||
            (severity(run.assessment) == severity(out.runs[w].assessment) && i < w)) {
          have[y] = true;
          out.worst[y] = i;
          out.worst_history[y] = std::move(result);
        }
      },
      progress);
  // Safe stand-offs: per yield, heading, speed, scanning the stand-offs from the largest down.
  std::vector<std::size_t> by_range(study.ranges.size());
  for (std::size_t k = 0; k < by_range.size(); ++k) by_range[k] = k;
  std::stable_sort(by_range.begin(), by_range.end(), [&](std::size_t a, std::size_t b) { return study.ranges[a] > study.ranges[b]; });
  const std::size_t nh = study.headings.size(), nu = study.speeds.size(), nr = study.ranges.size();
  for (std::size_t y = 0; y < study.yields_kt.size(); ++y)
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t u = 0; u < nu; ++u) {
        SafeStandOff s{study.yields_kt[y], study.headings[h], study.speeds[u], kInf, kInf};
        bool survival_ok = true, operability_ok = true;
        for (std::size_t k : by_range) {
          const Verdict v = out.runs[((y * nr + k) * nh + h) * nu + u].assessment.verdict;
          survival_ok = survival_ok && v != Verdict::SurvivalExceeded;
          operability_ok = operability_ok && v == Verdict::Safe;
          if (survival_ok) s.survival = study.ranges[k];
          if (operability_ok) s.operability = study.ranges[k];
        }
        out.safe_stand_offs.push_back(s);
      }
  return out;
}

}  // namespace seakeep::seakeeping
