// ACV kernel benchmarks (issue 6): values per second of each method at tol 1e-6 (items/s =
// values/s), and the wall time of the report-sized table (26 slices, Rx 0..25 and Ry 0..1.5 at 0.1,
// h = 1, alpha = 5, beta = 0.5) on 2 threads. Run:
//   ./build/bench/acv_kernel_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "seakeep/acv_kernel/kernel_table.hpp"
#include "seakeep/acv_kernel/ks_kernel.hpp"
#include "seakeep/acv_kernel/vehicle_waves.hpp"

namespace ak = seakeep::acv_kernel;

namespace {
const ak::KernelParams kReport{1.0, 5.0, 0.5};
// A mix of near-field, front and far-field points of the report table.
const std::vector<std::array<double, 3>> kPoints = {
    {0.5, 0.0, 1.0}, {1.2, 0.7, 2.75}, {4.0, 0.5, 3.0}, {7.5, 1.0, 6.0}, {15.0, 1.5, 4.0}, {24.0, 0.3, 6.0}};

void point_method(benchmark::State& state, ak::KernelMethod m, bool replica = false) {
  ak::KernelOptions o;
  o.tol = 1e-6;
  o.replica_1975 = replica;
  for (auto _ : state)
    for (const auto& p : kPoints) benchmark::DoNotOptimize(ak::ks_evaluate(m, kReport, p[0], p[1], p[2], o));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kPoints.size()));
}
}  // namespace

static void BM_Series(benchmark::State& s) { point_method(s, ak::KernelMethod::series); }
static void BM_Direct(benchmark::State& s) { point_method(s, ak::KernelMethod::direct); }
static void BM_FftSinglePoint(benchmark::State& s) { point_method(s, ak::KernelMethod::fft); }
static void BM_Replica1975(benchmark::State& s) { point_method(s, ak::KernelMethod::series, true); }
BENCHMARK(BM_Series)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Direct)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FftSinglePoint)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Replica1975)->Unit(benchmark::kMillisecond);

// One whole FFT slice of the report grid (251 x 16 values) at t = 6.
static void BM_FftSlice(benchmark::State& state) {
  ak::KernelOptions o;
  o.tol = 1e-6;
  for (auto _ : state) benchmark::DoNotOptimize(ak::ks_fft_slice(kReport, 6.0, 25.0, 1.5, 0.1, 0.1, o));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * 251 * 16));
}
BENCHMARK(BM_FftSlice)->Unit(benchmark::kMillisecond);

// The report-sized table on 2 threads (goal: under 10 s), at tol 1e-8.
static void BM_ReportTable(benchmark::State& state) {
  ak::TableSpec s;
  s.params = kReport;
  const auto t = ak::convolution_times(0.25, 24);
  s.times.assign(t.begin() + 1, t.end());
  for (int i = 0; i <= 250; ++i) s.rx.push_back(0.1 * i);
  for (int i = 0; i <= 15; ++i) s.ry.push_back(0.1 * i);
  s.tol = 1e-8;
  s.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ak::generate_table(s));
}
BENCHMARK(BM_ReportTable)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
