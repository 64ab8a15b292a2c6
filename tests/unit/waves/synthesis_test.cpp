// Realisations and superposition: FFT synthesis equals the direct sum of cosines, sample variance
// converges to m0, seeds reproduce records, encounter phases at speed, record decomposition,
// solitary wave and shoaling closed forms (seed 000 eqs. 60, 64).
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <random>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/waves/deterministic.hpp"
#include "seakeep/waves/realisation.hpp"
#include "seakeep/waves/spectrum.hpp"
#include "seakeep/waves/synthesis.hpp"

namespace sw = seakeep::waves;
using seakeep::core::kPi;

namespace {
sw::Jonswap test_spectrum() {
  sw::JonswapParameters p;
  p.hs = 3.0; p.tp = 9.0; p.gamma = 3.3; p.renormalise = true;
  return sw::Jonswap(p);
}
double sample_variance(const std::vector<double>& x) {
  double mean = 0, sq = 0;
  for (double v : x) mean += v;
  mean /= x.size();
  for (double v : x) sq += (v - mean) * (v - mean);
  return sq / x.size();
}
double max_abs(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}
// Reference: plain sum of cosines with std::cos, no recurrences.
std::vector<double> cosine_sum(const sw::SeaRealisation& r, double t0, double dt, std::size_t n) {
  std::vector<double> x(n, 0.0);
  for (std::size_t j = 0; j < n; ++j)
    for (const auto& c : r.components) x[j] += c.amplitude * std::cos(c.omega * (t0 + j * dt) + c.phase);
  return x;
}
}  // namespace

TEST(Synthesis, FftEqualsTheDirectSumOfCosines) {
  const auto s = test_spectrum();
  sw::RealisationOptions o;
  o.rule = sw::FrequencyRule::FftGrid;
  o.dt = 0.25;
  o.fft_size = sw::fft_friendly_size(4000);
  o.seed = 7;
  const auto sea = sw::random_phase_sea(s, o);
  ASSERT_GT(sea.components.size(), 50u);
  EXPECT_NEAR(sea.repeat_period, o.fft_size * o.dt, 1e-9);
  const std::size_t n = o.fft_size + 300;  // past one repeat period
  const auto one = sw::constant_transfer_function("zeta", 1.0, 0.0, 100.0);
  const auto fft = sw::response_time_series(sea, {one}, 0.0, 12.5, o.dt, n, sw::SynthesisMethod::Fft);
  const auto direct = sw::response_time_series(sea, {one}, 0.0, 12.5, o.dt, n, sw::SynthesisMethod::Direct);
  const auto reference = cosine_sum(sea, 12.5, o.dt, n);
  EXPECT_EQ(fft.method, "fft");
  double worst_fft = 0, worst_direct = 0;
  for (std::size_t j = 0; j < n; ++j) {
    worst_fft = std::max(worst_fft, std::abs(fft.values[0][j] - reference[j]));
    worst_direct = std::max(worst_direct, std::abs(direct.values[0][j] - reference[j]));
  }
  const double scale = max_abs(reference);
  std::printf("FFT vs sum of cosines: %.3e relative; blocked direct sum: %.3e\n", worst_fft / scale, worst_direct / scale);
  EXPECT_LT(worst_fft / scale, 1e-10);
  EXPECT_LT(worst_direct / scale, 1e-10);
}

TEST(Synthesis, FftRefusesFrequenciesOffTheGrid) {
  std::vector<sw::Harmonic> h{{0.123456, {1.0, 0.0}}};
  EXPECT_THROW(sw::synthesise_fft(h, 0.0, 0.1, 100, 128), seakeep::core::InputError);
  std::vector<sw::Harmonic> nyquist{{kPi / 0.1, {1.0, 0.0}}};
  EXPECT_THROW(sw::synthesise_fft(nyquist, 0.0, 0.1, 100, 128), seakeep::core::InputError);
}

TEST(Realisation, SampleVarianceOfALongRecordIsWithinTwoPercentOfM0) {
  const auto s = test_spectrum();
  const double m0 = 9.0 / 16.0;
  for (auto rule : {sw::FrequencyRule::EqualArea, sw::FrequencyRule::Randomised, sw::FrequencyRule::FftGrid}) {
    sw::RealisationOptions o;
    o.rule = rule;
    o.components = 400;
    o.seed = 2026;
    o.dt = 0.5;
    o.fft_size = sw::fft_friendly_size(3 * 3600 * 2);
    const auto sea = sw::random_phase_sea(s, o);
    const auto one = sw::constant_transfer_function("zeta", 1.0, 0.0, 100.0);
    const auto rec = sw::response_time_series(sea, {one}, 0.0, 0.0, 0.5, 3 * 3600 * 2);
    const double v = sample_variance(rec.values[0]);
    std::printf("rule %d: sample variance / m0 = %.4f (%zu components, %s)\n", static_cast<int>(rule), v / m0,
                sea.components.size(), rec.method.c_str());
    EXPECT_NEAR(v / m0, 1.0, 0.02) << static_cast<int>(rule);
  }
}

TEST(Realisation, SameSeedSameRecordOtherSeedOtherRecord) {
  const auto s = test_spectrum();
  sw::RealisationOptions o;
  o.rule = sw::FrequencyRule::Randomised;
  o.seed = 42;
  const auto a = sw::random_phase_sea(s, o), b = sw::random_phase_sea(s, o);
  o.seed = 43;
  const auto c = sw::random_phase_sea(s, o);
  ASSERT_EQ(a.components.size(), b.components.size());
  for (std::size_t i = 0; i < a.components.size(); ++i) {
    EXPECT_EQ(a.components[i].phase, b.components[i].phase);
    EXPECT_EQ(a.components[i].omega, b.components[i].omega);
  }
  EXPECT_NE(a.components[0].phase, c.components[0].phase);
  // The documented draw order (frequency, then phase, per component) on the standard engine:
  // the record depends only on the seed, never on the platform's distributions.
  std::mt19937_64 rng(42);
  rng();
  EXPECT_EQ(a.components[0].phase, 2 * kPi * sw::unit_uniform(rng()));
  EXPECT_TRUE(std::isinf(a.repeat_period));
  // 10000th output of mt19937_64 with the default seed is 9981545732273789042 (C++ standard [rand.predef]).
  std::mt19937_64 std_engine;
  std_engine.discard(9999);
  EXPECT_EQ(std_engine(), 9981545732273789042ull);
}

TEST(Synthesis, EncounterPhasesAtSpeedAndAtBodyPoints) {
  // Head and following seas at U = 12 m/s: the record at the origin and at a point (x, y) against
  // the explicit sum a cos(omega_e t - k (x cos mu + y sin mu) + eps), omega_e = omega - k U cos mu.
  const auto s = test_spectrum();
  for (double mu : {kPi, 0.4}) {
    sw::RealisationOptions o;
    o.components = 60;
    o.mean_heading = mu;
    o.seed = 3;
    const auto sea = sw::random_phase_sea(s, o);
    const double U = 12.0;
    const auto one = sw::constant_transfer_function("zeta0", 1.0, 0.0, 100.0, U);
    const auto rec = sw::response_time_series(sea, {one}, U, 0.0, 0.2, 2000, sw::SynthesisMethod::Auto, {{30.0, -5.0}});
    EXPECT_EQ(rec.method, "direct");
    double worst = 0, scale = 0;
    bool negative_encounter = false;
    for (std::size_t j = 0; j < 2000; j += 7) {
      const double t = 0.2 * j;
      double z0 = 0, zp = 0;
      for (const auto& c : sea.components) {
        const double we = c.omega - c.wavenumber * U * std::cos(c.heading);
        negative_encounter |= we < 0;
        z0 += c.amplitude * std::cos(we * t + c.phase);
        zp += c.amplitude * std::cos(we * t - c.wavenumber * (30.0 * std::cos(c.heading) - 5.0 * std::sin(c.heading)) + c.phase);
      }
      worst = std::max({worst, std::abs(rec.values[0][j] - z0), std::abs(rec.values[1][j] - zp)});
      scale = std::max(scale, std::abs(z0));
    }
    EXPECT_LT(worst / scale, 1e-11) << mu;
    if (mu < 1) {
      EXPECT_TRUE(negative_encounter);  // overtaking components present
    }
  }
}

TEST(Synthesis, VelocityTransferFunctionGivesTheTimeDerivative) {
  // H = i omega (velocity RAO) is interpolated exactly (amplitude linear, phase constant).
  const auto s = test_spectrum();
  sw::RealisationOptions o;
  o.components = 80;
  const auto sea = sw::random_phase_sea(s, o);
  sw::TransferFunction h;
  h.name = "velocity";
  h.omega = {0.0, 10.0};
  h.heading = {0.0};
  h.values = {{0.0, 1e-30}, {0.0, 10.0}};
  const auto rec = sw::response_time_series(sea, {h}, 0.0, 0.0, 0.3, 500);
  for (std::size_t j = 0; j < 500; j += 13) {
    double v = 0;
    for (const auto& c : sea.components) v -= c.amplitude * c.omega * std::sin(c.omega * 0.3 * j + c.phase);
    EXPECT_NEAR(rec.values[0][j], v, 1e-11);
  }
}

TEST(Deterministic, RecordDecompositionIsExactAndUnitResponseReturnsTheRecord) {
  const sw::SolitaryWave sol(2.0, 10.0);
  const auto record = sol.record(0.0, -60.0, 0.1, 1201);  // odd length on purpose
  const auto h = sw::decompose_record(record, -60.0, 0.1);
  const auto back = sw::synthesise_direct(h, -60.0, 0.1, record.size());
  for (std::size_t j = 0; j < record.size(); ++j) EXPECT_NEAR(back[j], record[j], 1e-12);
  const auto one = sw::constant_transfer_function("zeta", 1.0, 0.0, 1e3);
  const auto r = sw::deterministic_response(record, -60.0, 0.1, one, 0.0);
  for (std::size_t j = 0; j < record.size(); ++j) EXPECT_NEAR(r[j], record[j], 1e-12);
}

TEST(Solitary, ClosedFormsOfEquationSixty) {
  const double g = 9.80665, h = 3.0, d = 12.0;
  const sw::SolitaryWave w(h, d);
  EXPECT_NEAR(w.celerity(), std::sqrt(g * d) * (1 + h / (2 * d)), 1e-14);
  EXPECT_NEAR(w.alpha(), std::sqrt(3 * h / (4 * d * d * d)), 1e-16);
  EXPECT_NEAR(w.elevation(w.celerity() * 5.0, 5.0), h, 1e-14);
  const double vol = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
      [&](double x) { return w.elevation(x, 0.0); }, -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), 15, 1e-12);
  EXPECT_NEAR(vol / w.volume(), 1.0, 1e-9);
  EXPECT_THROW(sw::SolitaryWave(8.0, 10.0), seakeep::core::InputError);  // h/d = 0.8 > 0.78
}

TEST(Shoaling, EquationSixtyFourIsEnergyFluxConservation) {
  const double g = 9.80665;
  double kmin = 10;
  for (double depth : {0.5, 2.0, 5.0, 10.0, 30.0, 100.0}) {
    const double omega = 0.6;
    const double k = seakeep::core::wavenumber(omega, depth);
    const double ratio = (0.5 * g / omega) / seakeep::core::group_velocity(k, depth);
    EXPECT_NEAR(std::pow(sw::shoaling_coefficient(omega, depth), 2), ratio, 1e-12) << depth;
  }
  EXPECT_NEAR(sw::shoaling_coefficient(2.0, 1e4), 1.0, 1e-14);  // deep-water limit
  // shallow limit kh -> 0: K -> (2 kh)^(-1/2) (Green's law form)
  const double kh = seakeep::core::wavenumber(0.01, 1.0) * 1.0;
  EXPECT_NEAR(sw::shoaling_coefficient(0.01, 1.0) * std::sqrt(2 * kh), 1.0, 1e-4);
  for (double x = 0.05; x < 3; x += 1e-4) {  // minimum of K over kh (classical 0.913)
    const double w = std::sqrt(g * x * std::tanh(x));
    kmin = std::min(kmin, sw::shoaling_coefficient(w, 1.0));
  }
  std::printf("minimum shoaling coefficient %.5f\n", kmin);
  EXPECT_NEAR(kmin, 0.913, 1e-3);
}
