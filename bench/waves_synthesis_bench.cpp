// Issue 7 benchmark: a 3-hour record at dt = 0.1 s (108,000 samples) of 6 linear responses to a
// 1000-component long-crested sea, by FFT (the components on the FFT grid, repeat period 11,059 s)
// and by the direct sum of the same components. Run:
//   ./build/bench/waves_synthesis_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>

#include "seakeep/waves/realisation.hpp"
#include "seakeep/waves/spectrum.hpp"
#include "seakeep/waves/synthesis.hpp"

namespace sw = seakeep::waves;

namespace {
constexpr double kDt = 0.1;
constexpr std::size_t kSamples = 3 * 3600 * 10;

struct Setup {
  sw::SeaRealisation sea;
  std::vector<sw::TransferFunction> raos;
  std::size_t fft_size = 0;
  Setup() {
    sw::JonswapParameters p;
    p.hs = 4.0; p.tp = 10.0; p.renormalise = true;
    const sw::Jonswap s(p);
    fft_size = sw::fft_friendly_size(kSamples);
    const double dw = 2 * M_PI / (fft_size * kDt);
    sw::RealisationOptions o;
    o.rule = sw::FrequencyRule::FftGrid;
    o.dt = kDt;
    o.fft_size = fft_size;
    o.omega_min = 500 * dw;
    o.omega_max = 1499.5 * dw;  // 1000 grid frequencies
    o.mean_heading = M_PI * 0.75;
    o.seed = 11;
    sea = sw::random_phase_sea(s, o);
    for (int r = 0; r < 6; ++r) {  // six smooth synthetic RAO tables, 60 frequencies x 13 headings
      sw::TransferFunction h;
      h.name = std::string(1, static_cast<char>('0' + r));  // (GCC 12 -Wrestrict false positive on "r" + to_string)
      for (int i = 0; i < 60; ++i) h.omega.push_back(0.05 + 0.05 * i);
      for (int j = 0; j <= 12; ++j) h.heading.push_back(M_PI * j / 12);
      for (int j = 0; j <= 12; ++j)
        for (int i = 0; i < 60; ++i)
          h.values.push_back(std::polar(1.0 / (1.0 + std::pow(h.omega[i] - 0.5 - 0.1 * r, 2)), 0.3 * r + h.omega[i] + 0.1 * j));
      raos.push_back(std::move(h));
    }
  }
};
const Setup& setup() {
  static const Setup s;
  return s;
}

void BM_ResponseRecordFft(benchmark::State& state) {
  const auto& s = setup();
  for (auto _ : state) {
    auto rec = sw::response_time_series(s.sea, s.raos, 0.0, 0.0, kDt, kSamples, sw::SynthesisMethod::Fft, {}, s.fft_size);
    benchmark::DoNotOptimize(rec.values.data());
  }
  state.counters["components"] = static_cast<double>(s.sea.components.size());
}
BENCHMARK(BM_ResponseRecordFft)->Unit(benchmark::kMillisecond);

void BM_ResponseRecordDirect(benchmark::State& state) {
  const auto& s = setup();
  for (auto _ : state) {
    auto rec = sw::response_time_series(s.sea, s.raos, 0.0, 0.0, kDt, kSamples, sw::SynthesisMethod::Direct);
    benchmark::DoNotOptimize(rec.values.data());
  }
  state.counters["components"] = static_cast<double>(s.sea.components.size());
}
BENCHMARK(BM_ResponseRecordDirect)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
