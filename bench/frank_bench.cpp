// One section, one frequency: heave, sway, roll and beam-sea diffraction (all three modes plus
// exciting forces), for the plain scheme at 16, 32, 64 segments and the default scheme at 32.
// The solver is built once (the frequency-independent Rankine part is cached, as in a sweep);
// each iteration solves a new frequency so that nothing frequency-dependent is reused.
#include <benchmark/benchmark.h>

#include <cmath>

#include "seakeep/strip/frank.hpp"

namespace {

void run(benchmark::State& state, seakeep::strip::FrankScheme scheme) {
  seakeep::strip::FrankOptions options;
  options.segments = static_cast<int>(state.range(0));
  options.scheme = scheme;
  options.irregular_fix = seakeep::strip::IrregularFix::None;
  const seakeep::strip::FrankSolver solver(seakeep::strip::lewis_section(10.0, 4.0, 0.9), options);
  double omega = 0.6;
  for (auto _ : state) {
    auto r = solver.solve(omega);
    benchmark::DoNotOptimize(r);
    omega = omega < 1.2 ? omega + 1e-4 : 0.6;  // below the first irregular frequency
  }
}

void BM_FrankPlain(benchmark::State& state) { run(state, seakeep::strip::FrankScheme::Plain); }
void BM_FrankDefault(benchmark::State& state) { run(state, seakeep::strip::FrankScheme::Default); }

}  // namespace

BENCHMARK(BM_FrankPlain)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrankDefault)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
