// KS tables: generation (deterministic for any thread count, equal to direct evaluation), the
// binary file (round trip, refusal of mismatched parameters/versions, truncation/corruption by
// CRC-32), and the interpolation error at the report's 0.1 spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "seakeep/acv_kernel/kernel_table.hpp"
#include "seakeep/core/error.hpp"

namespace ak = seakeep::acv_kernel;

namespace {
std::vector<double> grid(double lo, double hi, double step) {
  std::vector<double> g;
  for (int i = 0; lo + i * step <= hi + 1e-9; ++i) g.push_back(lo + i * step);
  return g;
}
ak::TableSpec small_spec() {
  ak::TableSpec s;
  s.params = {1.0, 5.0, 0.5};
  s.times = {0.5, 1.0, 2.0};
  s.rx = grid(0.0, 25.0, 0.1);
  s.ry = grid(0.0, 1.0, 0.1);
  s.tol = 1e-8;
  return s;
}
const ak::KernelTable& small_table() {
  static const ak::KernelTable t = ak::generate_table(small_spec());
  return t;
}
}  // namespace

// CRC-32 check value of "123456789" is 0xCBF43926 (IEEE 802.3 / zlib).
TEST(KernelTable, Crc32CheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(ak::crc32(reinterpret_cast<const unsigned char*>(s), 9), 0xCBF43926u);
}

TEST(KernelTable, DeterministicForAnyThreadCountAndEqualToSeries) {
  ak::TableSpec s = small_spec();
  s.threads = 1;
  const std::string one = ak::serialize_table(ak::generate_table(s));
  s.threads = 2;
  EXPECT_EQ(ak::serialize_table(ak::generate_table(s)), one);
  const ak::KernelTable& t = small_table();
  EXPECT_LE(t.max_error(), 1e-7);
  for (std::size_t it = 0; it < s.times.size(); ++it)
    for (std::size_t ix : {0u, 5u, 13u, 40u})
      for (std::size_t iy : {0u, 4u, 10u}) {
        const double ref = ak::ks_series(s.params, s.rx[ix], s.ry[iy], s.times[it]).value;
        EXPECT_NEAR(t.at(it, ix, iy), ref, 1e-7) << it << " " << ix << " " << iy;
      }
  // Trimmed slices: the early slice stores fewer rx entries, and what is cut is small.
  EXPECT_LT(t.stored_rx[0], static_cast<int>(s.rx.size()));
  ASSERT_LT(t.stored_rx[0], static_cast<int>(s.rx.size()));
  const double beyond = ak::ks_series(s.params, s.rx[t.stored_rx[0]], 0.0, s.times[0]).value;
  EXPECT_LT(std::abs(beyond), 1e-8);
}

TEST(KernelTable, FileRoundTripAndRefusals) {
  const ak::KernelTable& t = small_table();
  const auto dir = std::filesystem::temp_directory_path() / "seakeep_acv_table_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "t.kst").string();
  ak::write_table(path, t);
  const ak::KernelTable back = ak::read_table_expecting(path, t.spec.params);
  EXPECT_EQ(ak::serialize_table(back), ak::serialize_table(t));

  auto field_of = [](const auto& fn) {
    try {
      fn();
    } catch (const seakeep::core::InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of([&] { ak::read_table_expecting(path, {1.0, 10.0, 0.5}); }), "alpha");
  EXPECT_EQ(field_of([&] { ak::read_table_expecting(path, {0.5, 5.0, 0.5}); }), "depth");
  EXPECT_EQ(field_of([&] { ak::read_table_expecting(path, {ak::kDeepWater, 5.0, 0.5}); }), "depth");

  const std::string bytes = ak::serialize_table(t);
  EXPECT_EQ(field_of([&] { ak::parse_table(bytes.substr(0, bytes.size() - 100), "cut"); }), "checksum");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x01;
  EXPECT_EQ(field_of([&] { ak::parse_table(flipped, "flip"); }), "checksum");
  std::string v2 = bytes;
  v2[8] = 2;
  EXPECT_EQ(field_of([&] { ak::parse_table(v2, "v2"); }), "version");
  EXPECT_EQ(field_of([&] { ak::parse_table("not a table", "junk"); }), "magic");
}

// Interpolation error at spacing 0.1 (the report's suggestion), at cell centres where it is
// largest, against direct evaluation; the cubic option is more accurate than the report's
// 3-point Lagrange.
TEST(KernelTable, InterpolationErrorAtSpacing01) {
  const ak::KernelTable& t = small_table();
  const auto& s = t.spec;
  double worst3 = 0.0;
  double worst4 = 0.0;
  for (std::size_t it = 0; it < s.times.size(); ++it)
    for (double x : {0.05, 0.45, 0.95, 1.05, 1.55, 2.25, 3.35})
      for (double y : {0.05, 0.25, 0.45, 0.55, 0.85}) {
        const double ref = ak::ks_series(s.params, x, y, s.times[it]).value;
        worst3 = std::max(worst3, std::abs(ak::interpolate(t, it, x, y, ak::Interpolation::lagrange3) - ref));
        worst4 = std::max(worst4, std::abs(ak::interpolate(t, it, x, y, ak::Interpolation::cubic) - ref));
      }
  std::printf("interpolation error at spacing 0.1 (h=1, alpha=5): lagrange3 %.3e, cubic %.3e\n", worst3, worst4);
  EXPECT_LT(worst4, worst3);
  // Measured: 2.1e-2 (3-point) and 7.5e-3 (cubic), largest at the patch edge x ~ 1 at t = 0.5.
  EXPECT_LT(worst3, 3e-2);
  // At table nodes interpolation returns the node value; beyond the grid it is 0, and it is even.
  EXPECT_DOUBLE_EQ(ak::interpolate(t, 1, 0.5, 0.2), t.at(1, 5, 2));
  EXPECT_DOUBLE_EQ(ak::interpolate(t, 1, -0.5, -0.2), t.at(1, 5, 2));
  EXPECT_EQ(ak::interpolate(t, 1, 26.0, 0.0), 0.0);
}
