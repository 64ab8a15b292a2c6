// 100 s of simulated time for the SES example (seed 000's craft) in seed 000 Table 3's wave
// (80 kt, H = 5 ft, T = 6 s, head seas), output every 0.05 s, with constant coefficients and with
// radiation memory: the integration alone, the set-up (solve(), sections, kernel) done once
// outside the timing. Issue 18's goal: under 0.2 s (seed 000 quotes
// 19 s on a CDC 7600 for 100 s).
#include <benchmark/benchmark.h>

#include "../seakeeping/src/simulation_setup.hpp"
#include "seakeep/seakeeping/case_file.hpp"
#include "seakeep/seakeeping/simulation.hpp"

namespace {

using namespace seakeep;

seakeeping::PreparedSimulation prepared(const std::string& integrator, const std::string& memory) {
  const auto c = seakeeping::read_case_file(std::string(SEAKEEP_EXAMPLES_DIR) + "/ses2000/ses2000.toml");
  seakeeping::SimulationRequest q;
  q.wave.kind = seakeeping::WaveTrain::Kind::Regular;
  q.wave.height = 1.524;
  q.wave.period = 6.0;
  q.speed = 41.15556;
  q.heading = 3.141592653589793;
  q.duration = 100.0;
  q.dt = 0.05;
  q.integrator = integrator;
  q.memory = memory;
  return seakeeping::prepare_simulation(c, q);
}

void BM_SesTable3_100s(benchmark::State& state, const char* integrator, const char* memory) {
  const auto p = prepared(integrator, memory);
  long calls = 0;
  for (auto _ : state) {
    const auto out = timedomain::run(p.model, p.options);
    calls = out.evaluations;
    benchmark::DoNotOptimize(out.rows.data());
  }
  state.counters["rhs_calls"] = static_cast<double>(calls);
}

BENCHMARK_CAPTURE(BM_SesTable3_100s, dopri5, "dopri5", "constant")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SesTable3_100s, rk4, "rk4", "constant")->Unit(benchmark::kMillisecond);
// Radiation memory (Cummins): 601-sample 6 x 6 kernel (dt 0.05 s, t_max 30 s), one node per 0.05 s.
BENCHMARK_CAPTURE(BM_SesTable3_100s, dopri5_cummins, "dopri5", "cummins")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SesTable3_100s, rk4_cummins, "rk4", "cummins")->Unit(benchmark::kMillisecond);

// An explosion run of seed 000 Table 5's matrix: 1 kt at 7,500 ft, head seas, 50 kt, RK4, from 20 s
// before the front meets the craft (seakeep envelope's start) to the near-field stop: the exact
// crater field's table (waves::exact_elevation_history per range) and the integration, the
// craft's set-up outside the timing.
void BM_SesExplosionRun(benchmark::State& state) {
  const auto c = seakeeping::read_case_file(std::string(SEAKEEP_EXAMPLES_DIR) + "/ses2000/ses2000.toml");
  seakeeping::SimulationRequest q;
  q.wave.kind = seakeeping::WaveTrain::Kind::Explosion;
  q.wave.yield_kt = 1.0;
  q.wave.range = 2286.0;
  q.speed = 25.72222;
  q.heading = 3.141592653589793;
  q.start_time = 25.0;
  q.duration = 75.0;
  q.dt = 0.05;
  q.integrator = "rk4";
  const seakeeping::SimulationSession session(c);
  (void)session.run(q);  // the shared set-up
  for (auto _ : state) {
    const auto out = session.run(q);
    benchmark::DoNotOptimize(out.rows.data());
  }
}
BENCHMARK(BM_SesExplosionRun)->Unit(benchmark::kMillisecond);

}  // namespace
