// Theodorsen's C(k) and the gust factors of EXCIT (foils/theodorsen.hpp).
#include "seakeep/foils/theodorsen.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seakeep/core/csv.hpp"

namespace seakeep::foils {
namespace {

using cd = std::complex<double>;

// Independent high-precision values: mpmath hankel2 at 40 digits (tools/gen_theodorsen_reference.py).
TEST(Theodorsen, MatchesMpmathTo1e12) {
  const core::CsvTable t = core::read_csv_file(SEAKEEP_VALIDATION_DATA_DIR "/theodorsen_mpmath.csv");
  const std::size_t k = t.column("k"), re = t.column("re"), im = t.column("im");
  ASSERT_GE(t.rows.size(), 20u);
  for (const auto& r : t.rows) {
    const cd c = theodorsen(r.values[k]);
    EXPECT_NEAR(c.real(), r.values[re], 1e-12) << "k = " << r.values[k];
    EXPECT_NEAR(c.imag(), r.values[im], 1e-12) << "k = " << r.values[k];
  }
}

// Shared reference table (mpmath, 30 digits, rounded to 10 decimals): C(k) and the Sears function
// referred to mid-chord, S = C (J0 - i J1) + i J1, which is the frozen-gust case k3 = k1.
TEST(Theodorsen, MatchesSharedTableAndSearsFunction) {
  const core::CsvTable t = core::read_csv_file(SEAKEEP_VALIDATION_DATA_DIR "/theodorsen_sears.csv");
  const std::size_t k = t.column("k"), f = t.column("f"), g = t.column("g"), sr = t.column("res_mid"),
                    si = t.column("ims_mid");
  ASSERT_GE(t.rows.size(), 30u);
  for (const auto& r : t.rows) {
    const double kk = r.values[k];
    const cd c = theodorsen(kk);
    EXPECT_NEAR(c.real(), r.values[f], 6e-11) << "k = " << kk;
    EXPECT_NEAR(c.imag(), r.values[g], 6e-11) << "k = " << kk;
    const GustFactors s = gust_factors(kk, kk);
    EXPECT_NEAR(s.lift.real(), r.values[sr], 6e-11) << "k = " << kk;
    EXPECT_NEAR(s.lift.imag(), r.values[si], 6e-11) << "k = " << kk;
    // A frozen gust's lift acts at the quarter chord: the mid-chord moment per pi rho U b^2 w0
    // equals the lift per 2 pi rho U b w0.
    EXPECT_NEAR(std::abs(s.moment - s.lift), 0.0, 1e-14) << "k = " << kk;
  }
}

TEST(Theodorsen, Limits) {
  EXPECT_EQ(theodorsen(0.0), cd(1.0, 0.0));
  EXPECT_EQ(theodorsen(INFINITY), cd(0.5, 0.0));
  // C(k) = 1/2 + O(1/k): k |C - 1/2| stays bounded, Im C -> -1/(8k) (Hankel asymptotics).
  for (double k : {1e3, 1e4, 1e5, 1e6}) {
    const cd c = theodorsen(k);
    EXPECT_LT(std::abs(c - 0.5) * k, 0.2) << k;
    EXPECT_NEAR(c.imag() * k, -0.125, 1e-3) << k;
  }
  // C(k) -> 1 as k -> 0 (1 - C = O(k ln k)): below 1e-4 at k = 1e-6 (mpmath: 1.4e-5).
  EXPECT_LT(std::abs(theodorsen(1e-6) - 1.0), 1e-4);
  EXPECT_EQ(theodorsen(-0.3), std::conj(theodorsen(0.3)));
}

// k3 = 0: the gust is uniform along the chord, i.e. the plate plunges through still water with
// upwash w0: Theodorsen's plunging plate, lift C + i k1 / 2 and mid-chord moment C (a = 0).
TEST(GustFactors, UniformGustIsTheodorsenPlunge) {
  for (double k1 : {0.01, 0.3, 2.0}) {
    const GustFactors f = gust_factors(k1, 0.0);
    EXPECT_NEAR(std::abs(f.lift - (theodorsen(k1) + cd(0.0, 0.5 * k1))), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(f.moment - theodorsen(k1)), 0.0, 1e-15);
  }
  // The lift slope scales the circulatory part only.
  const GustFactors half = gust_factors(0.4, 0.0, 0.5);
  EXPECT_NEAR(std::abs(half.lift - (0.5 * theodorsen(0.4) + cd(0.0, 0.2))), 0.0, 1e-15);
  // Reversed wave direction: J1, J3 change sign.
  const GustFactors p = gust_factors(0.5, 0.7), m = gust_factors(0.5, -0.7);
  EXPECT_NEAR(std::abs((p.lift - m.lift) - (-2.0 * cd(0, 1) * theodorsen(0.5) * std::cyl_bessel_j(1.0, 0.7))), 0.0, 1e-15);
}

}  // namespace
}  // namespace seakeep::foils
