// Cost per call of expint_e1_scaled, wave_term_p and expint_e1 over fixed argument sets: the
// typical Green-function arguments (left half plane, |u| 0.1 ... 30, and close to the negative
// real axis) and one set per branch of core/src/expint.cpp. Each set holds 1024 points drawn with
// a fixed seed and is cycled through, so the timings include branch mispredictions of a realistic
// mix. Run: expint_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "seakeep/core/expint.hpp"

namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// Points z = r e^{i theta} with log-uniform r in [r_lo, r_hi] and uniform theta in [t_lo, t_hi],
// kept if accept(z).
template <class Accept>
std::vector<cd> make_set(double r_lo, double r_hi, double t_lo, double t_hi, Accept accept) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> lr(std::log(r_lo), std::log(r_hi)), th(t_lo, t_hi);
  std::vector<cd> set;
  while (set.size() < 1024) {
    const cd z = std::polar(std::exp(lr(rng)), th(rng));
    if (accept(z)) set.push_back(z);
  }
  return set;
}
auto any = [](cd) { return true; };
double dist(cd z) { return std::abs(z) + z.real(); }  // d = |z| + Re z, 0 on the negative axis
double from_cut(cd z) { return std::abs(std::arg(-z)); }  // angle from the negative real axis

enum set_id {
  left_half,      // |z| in [0.1, 30], Re z <= 0: where the Frank Green function lives
  near_axis,      // |z| in [0.1, 30], within 1e-3 rad of the negative real axis (both sides)
  series_small,   // Ramanujan series: |z| < 2, more than 0.45 rad from the negative axis
  series_mid,     // Ramanujan series: 2 <= |z| < 8, d = |z| + Re z < 3, > 0.45 rad from the axis
  taylor_axis,    // Taylor disks: 0.2 <= |z| < 41, within 0.3 rad of the negative real axis
  cf_mid,         // continued fraction: 12 <= |z| < 41, 60 ... 100 degrees
  cf_large,       // continued fraction: 41 <= |z| < 2048
  asymptotic,     // asymptotic series: |z| >= 2048
  zero_patch,     // Taylor patches about the complex zeros of P (P only; S and E1 take the
                  // series or the continued fraction there)
};

const std::vector<cd>& points(int id) {
  static const std::vector<std::vector<cd>> sets = {
      make_set(0.1, 30.0, kPi / 2, 3 * kPi / 2, any),
      make_set(0.1, 30.0, kPi - 1e-3, kPi + 1e-3, any),
      make_set(1e-6, 2.0, -kPi, kPi, [](cd z) { return from_cut(z) > 0.45; }),
      make_set(2.0, 8.0, kPi / 2, 3 * kPi / 2,
               [](cd z) { return dist(z) < 3.0 && from_cut(z) > 0.45; }),
      make_set(0.2, 41.0, kPi - 0.3, kPi + 0.3, any),
      make_set(12.0, 41.0, kPi / 3, 0.55 * kPi, any),
      make_set(41.0, 2048.0, -kPi, kPi, any),
      make_set(2048.0, 1e5, -kPi, kPi, any),
      make_set(5.0, 13.5, 1.7, 2.2, [](cd z) {
        return std::abs(z - cd(-3.0073, 5.9667)) < 0.9 || std::abs(z - cd(-3.6878, 12.3538)) < 0.9;
      }),
  };
  return sets[id];
}

template <cd (*F)(cd)>
void run(benchmark::State& state) {
  const std::vector<cd>& z = points(static_cast<int>(state.range(0)));
  F(z[0]);  // build the tables outside the timing
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(F(z[i]));
    i = (i + 1) & 1023;
  }
}

void BM_expint_e1_scaled(benchmark::State& s) { run<seakeep::core::expint_e1_scaled>(s); }
void BM_wave_term_p(benchmark::State& s) { run<seakeep::core::wave_term_p>(s); }
void BM_expint_e1(benchmark::State& s) { run<seakeep::core::expint_e1>(s); }

void sets(benchmark::internal::Benchmark* b) {
  b->ArgName("set");
  for (int id = left_half; id <= zero_patch; ++id) b->Arg(id);
}

}  // namespace

BENCHMARK(BM_expint_e1_scaled)->Apply(sets);
BENCHMARK(BM_wave_term_p)->Apply(sets);
BENCHMARK(BM_expint_e1)->Arg(left_half)->Arg(near_axis)->ArgName("set");
