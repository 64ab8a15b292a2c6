// The explosion-wave vulnerability envelope (issue 18, `seakeep envelope`; docs/envelope.md; seed
// 000 = Tetra Tech 1977, section 7): time-domain runs over yield x stand-off x heading x speed,
// each judged by the survival and operability criteria of envelope_criteria.hpp, the envelope
// table, the smallest safe stand-off per heading and the worst run of every yield.
// The simulator is a parameter (seakeeping::simulate in the command), so the study is tested on
// analytic models.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "seakeep/seakeeping/envelope_criteria.hpp"
#include "seakeep/seakeeping/simulation.hpp"
#include "seakeep/waves/explosion.hpp"

namespace seakeep::seakeeping {

struct EnvelopeStudy {
  std::vector<double> yields_kt;      // kt TNT, > 0 (--yields)
  std::vector<double> ranges;         // m, > 0: stand-off from the burst to G at the burst, t = 0 (--ranges)
  std::vector<double> headings;       // rad, wave heading mu (180 deg = head seas; docs/conventions.md) (--headings)
  std::vector<double> speeds = {0.0};  // m/s, >= 0 (--speeds)
  double depth = std::numeric_limits<double>::infinity();  // m (--depth)
  std::optional<double> burst_depth;  // m, < 0 below the surface (--burst-depth); unset: the correlations' default
  std::optional<double> duration;     // s (--duration); unset: explosion_timing() per run
  double dt = 0.05;                   // s, output step (--dt)
  // rk4 (fixed dt) by default: the maxima at dt = 0.05 s agree with dopri5's (docs/envelope.md
  // "Integration"), at a tenth of the cost (--integrator).
  std::string integrator = "rk4";
  // s: the simulation's settling time. Without --duration each run starts this long before the
  // front of the waves meets the craft (at rest in calm water until then), and ends at the
  // timing's duration; with --duration the runs start at the burst.
  double startup = 20.0;
  // s: the longest simulated time of a run without --duration (--max-duration). A craft receding
  // at nearly the group velocity of the packet's end meets it only after an hour (0.5 kt at
  // 20,000 ft, 77 deg, 50 kt: the end at 4,064 s); 1,200 s still covers the maximum wave of
  // every run of the example matrix. A capped run carries a warning.
  double max_duration = 1200.0;
  int threads = 0;                    // workers over runs; 0 = all cores (--threads)
  // InputError naming the option (--yields, ...) for an empty list, a non-positive yield or
  // stand-off, a negative speed, a non-finite heading, dt <= 0, duration <= dt.
  void validate() const;
};

// One run of the matrix.
struct EnvelopePoint {
  double yield_kt = 0.0, range = 0.0, heading = 0.0, speed = 0.0;
};
// The runs in table order: yield outermost, then stand-off, heading, speed (each in the order given).
std::vector<EnvelopePoint> envelope_matrix(const EnvelopeStudy& study);

// When the explosion's waves meet the craft (burst at t = 0, docs/envelope.md "Duration"). The
// craft recedes from the burst at v = U cos mu, so a wave group of velocity c_g is met at
// t = r0 / (c_g - v) (never when c_g <= v). The leading packet is the first two lobes of
// J3(k R0) in the crater's spectrum (Kajiura 1963; seed 000 eq. 52): its front is where
// J3(k R0) = 0.1 of its first maximum, its end the second zero of J3.
struct ExplosionTiming {
  waves::MaximumWave wave;    // seed 000 eqs. 53-59 at the initial stand-off
  double recession_speed = 0.0;  // v = U cos mu [m/s]
  double front = 0.0, peak = 0.0, end = 0.0;  // arrival times [s] (+inf: never met)
  double duration = 0.0;      // end + 3 periods of the maximum wave, or (end never met) the
                              // hovering craft's; shallow water (solitary wave): 1.5 x its arrival
};
ExplosionTiming explosion_timing(const EnvelopeStudy& study, const EnvelopePoint& point);

// The simulation request of one run.
SimulationRequest envelope_request(const EnvelopeStudy& study, const EnvelopePoint& point, double start, double duration);

enum class Verdict { Safe = 0, OperabilityExceeded = 1, SurvivalExceeded = 2 };
const char* to_string(Verdict v);  // "safe", "operability_exceeded", "survival_exceeded"

// The criteria applied to one simulation. Measures per criterion (EnvelopeQuantity order): the
// maximum (or minimum, is_minimum()) over the run, NaN when the simulation has no such column; a
// non-finite sample counts as beyond every limit (+inf / -inf). The verdict is the worst level
// exceeded; the deciding criterion is the one of that level exceeded first in time (ties: the
// criteria order).
struct RunAssessment {
  std::array<double, kEnvelopeQuantities> measures{};
  std::array<double, kEnvelopeQuantities> operability_time{}, survival_time{};  // first exceedance [s], NaN: never
  Verdict verdict = Verdict::Safe;
  std::optional<EnvelopeQuantity> deciding;
  double decided_at = std::numeric_limits<double>::quiet_NaN();  // s
  // Largest fraction of a limit used, per level: |x|max / L for maxima (L > 0), (x0 - xmin) /
  // (x0 - L) for minima (x0 the first sample); >= 1 at or beyond a limit; NaN when no limit applies.
  double survival_utilisation = std::numeric_limits<double>::quiet_NaN();
  double operability_utilisation = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> warnings;  // criteria with limits that the simulation cannot feed
};
RunAssessment assess_run(const SimulationResult& result, const EnvelopeCriteria& criteria);

struct EnvelopeRun {
  EnvelopePoint point;
  ExplosionTiming timing;
  // s: the run starts at `start` on the burst's clock (the start-up before the front's arrival,
  // the craft at rest until then: run_envelope) and is simulated for `duration`.
  double start = 0.0, duration = 0.0;
  RunAssessment assessment;
  std::vector<std::string> warnings;  // the simulation's and the timing's
};

// Smallest computed stand-off beyond which every computed stand-off is safe at a level, per
// yield, heading and speed (seed 000 Fig. 22 reads the same way): +inf when the largest is not.
struct SafeStandOff {
  double yield_kt = 0.0, heading = 0.0, speed = 0.0;
  double survival = 0.0;     // m: no survival criterion exceeded from here out
  double operability = 0.0;  // m: safe (no criterion exceeded) from here out
};

struct EnvelopeResult {
  EnvelopeStudy study;
  EnvelopeCriteria criteria;
  std::vector<EnvelopeRun> runs;        // envelope_matrix order
  std::vector<std::size_t> worst;       // per yield: index of its worst run
  std::vector<SimulationResult> worst_history;  // per yield: that run's time histories
  std::vector<SafeStandOff> safe_stand_offs;    // yield, heading, speed order
};

using Simulator = std::function<SimulationResult(const SimulationRequest&)>;
// Runs the matrix in parallel (core::parallel_for over runs; the same result for any thread
// count). The worst run of a yield: highest verdict, then largest survival utilisation, then
// operability utilisation, then the first in table order. progress(done, total) as parallel_for.
EnvelopeResult run_envelope(const EnvelopeStudy& study, const EnvelopeCriteria& criteria, const Simulator& simulator,
                            const std::function<void(std::size_t, std::size_t)>& progress = {});

// Outputs (docs/envelope.md "Outputs"): envelope.csv, summary.json, and a simulation's time
// histories as CSV (its columns, one row per output step).
std::string envelope_csv(const EnvelopeResult& result);
std::string envelope_summary_json(const EnvelopeResult& result, const std::string& case_name);
std::string simulation_csv(const SimulationResult& result);

}  // namespace seakeep::seakeeping
