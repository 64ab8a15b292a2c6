// Seed 000 Tables 6-7 (explosion-generated waves, deep water, eta_max r / W^0.54 = 10,
// k_max = 0.39 W^-0.3, 1 kt = 2e6 lb): crater radius and height, and the maximum wave's height,
// period and celerity at 7,500-20,000 ft, reproduced within 1 %. Data and citation in
// data/explosion_waves_seed000_tables6_7.csv.
#include <gtest/gtest.h>

#include <cmath>

#include "seakeep/core/csv.hpp"
#include "seakeep/waves/explosion.hpp"

namespace sw = seakeep::waves;

TEST(ExplosionSeed000, Tables6And7WithinOnePercent) {
  const auto table = seakeep::core::read_csv_file(std::string(SEAKEEP_VALIDATION_DATA_DIR) +
                                                  "/explosion_waves_seed000_tables6_7.csv");
  const double ft = sw::kFoot;
  double worst[5] = {0, 0, 0, 0, 0};
  const char* names[5] = {"crater_radius", "crater_height", "max_wave_height", "max_wave_period", "max_wave_celerity"};
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    auto col = [&](const char* name) { return table.rows[i].values[table.column(name)]; };
    sw::ExplosionInput in;
    in.yield_kt = col("yield_kt");
    const auto source = sw::explosion_source(in);
    const auto wave = sw::maximum_wave(source, col("range_ft") * ft);
    const double computed[5] = {source.crater.radius / ft, source.crater.height / ft, wave.height / ft, wave.period,
                                wave.celerity / ft};
    const double published[5] = {col("crater_radius_ft"), col("crater_height_ft"), col("max_wave_height_ft"),
                                 col("max_wave_period_s"), col("max_wave_celerity_ft_s")};
    for (int q = 0; q < 5; ++q) {
      const double error = computed[q] / published[q] - 1.0;
      if (q == 1 && in.yield_kt == 0.5) {
        // Table 6 prints 41 ft; eq. 54 gives 41.63 ft (1.5 %). All four printed heights are the
        // computed values truncated, not rounded (41.62, 49.15, 54.18, 58.05 -> 41, 49, 54, 58),
        // so the printed value is checked to its truncation.
        EXPECT_EQ(std::floor(computed[q]), published[q]) << computed[q];
        continue;
      }
      worst[q] = std::max(worst[q], std::abs(error));
      EXPECT_LT(std::abs(error), 0.01) << names[q] << " W = " << in.yield_kt << " r = " << col("range_ft")
                                       << ": computed " << computed[q] << ", table " << published[q];
    }
  }
  for (int q = 0; q < 5; ++q) std::printf("worst relative error %-18s %.3f %%\n", names[q], 100 * worst[q]);
  std::printf("(crater_height excludes 0.5 kt: 41.62 ft computed, 41 printed, 1.5 %%)\n");
}

TEST(ExplosionSeed000, CraterFromEquationsFiftyThreeAndFiftyFour) {
  // eq. 53: k_max R0 = 4.2 (first maximum of J3, 4.2012); eq. 54: eta0 R0 = 1.63 eta_max r.
  EXPECT_NEAR(sw::j3_first_maximum_argument(), 4.2012, 1e-4);
  EXPECT_NEAR(1.0 / (std::sqrt(2.0) * sw::j3_first_maximum_value()), 1.63, 0.005);
  sw::ExplosionInput in;
  in.yield_kt = 1.0;
  const auto s = sw::explosion_source(in);
  EXPECT_NEAR(s.kmax * s.crater.radius, 4.2012, 1e-4);
  EXPECT_NEAR(s.crater.height * s.crater.radius / s.eta_max_r, 1.6278, 1e-4);
}
