// KS tables: generation (deterministic for any thread count, equal to direct evaluation), the
// binary file (round trip, refusal of mismatched parameters/versions, truncation/corruption by
// CRC-32), and the interpolation error at the report's 0.1 spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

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

// Rewrites the CRC-32 trailer after an edit (to reach the checks behind the checksum).
std::string with_crc(std::string b) {
  const std::uint32_t c = ak::crc32(reinterpret_cast<const unsigned char*>(b.data()), b.size() - 4);
  std::memcpy(&b[b.size() - 4], &c, 4);
  return b;
}
// Header offsets of version 2: magic 8, version 4, depth alpha beta tol 32, method trim 8.
constexpr std::size_t kStorageOffset = 52;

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
  std::string v3 = bytes;
  v3[8] = 3;
  EXPECT_EQ(field_of([&] { ak::parse_table(v3, "v3"); }), "version");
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

// int16 storage (issue 6: "16-bit quantised values with the stated quantisation error"): every
// value within scale / 2 = max|KS| / 65534 of the f64 table, the stated error in the header,
// a file about 4 x smaller, a bitwise round trip; a header whose stated error disagrees with its
// slice scales, an unknown storage code, and f64 storage with a nonzero stated error are refused;
// version 1 files (f64, no storage fields) are still read.
TEST(KernelTable, Int16StorageStatesItsQuantisationError) {
  const ak::KernelTable& t = small_table();
  ak::KernelTable q = t;
  q.spec.storage = ak::ValueStorage::int16;
  const std::string bytes = ak::serialize_table(q);
  const ak::KernelTable back = ak::parse_table(bytes, "q16");
  ASSERT_EQ(back.spec.storage, ak::ValueStorage::int16);
  double max_ks = 0.0, worst = 0.0;
  for (std::size_t it = 0; it < t.values.size(); ++it)
    for (std::size_t i = 0; i < t.values[it].size(); ++i) {
      max_ks = std::max(max_ks, std::abs(t.values[it][i]));
      worst = std::max(worst, std::abs(back.values[it][i] - t.values[it][i]));
      ASSERT_LE(std::abs(back.values[it][i] - t.values[it][i]), 0.5 * back.slice_scale[it] * (1 + 1e-12));
    }
  EXPECT_LE(worst, back.quantisation_error() * (1 + 1e-12));
  EXPECT_NEAR(back.quantisation_error(), max_ks / 65534.0, 1e-12 * max_ks);
  double stated;
  std::memcpy(&stated, bytes.data() + kStorageOffset + 4, 8);
  EXPECT_EQ(stated, back.quantisation_error());
  std::printf("int16 storage: quantisation error %.3e (max |KS| %.3f), file %zu bytes vs %zu (f64)\n", worst, max_ks,
              bytes.size(), ak::serialize_table(t).size());
  EXPECT_LT(bytes.size(), ak::serialize_table(t).size() / 3);
  EXPECT_EQ(ak::serialize_table(back), bytes);

  auto field_of = [](const std::string& b) {
    try {
      ak::parse_table(b, "edited");
    } catch (const seakeep::core::InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  std::string lie = bytes;
  const double half = 0.5 * stated;
  std::memcpy(&lie[kStorageOffset + 4], &half, 8);
  EXPECT_EQ(field_of(with_crc(lie)), "quantisation_error");
  std::string code = bytes;
  code[kStorageOffset] = 7;
  EXPECT_EQ(field_of(with_crc(code)), "storage");
  std::string f64 = ak::serialize_table(t);
  std::memcpy(&f64[kStorageOffset + 4], &half, 8);
  EXPECT_EQ(field_of(with_crc(f64)), "quantisation_error");

  // Version 1: the same bytes without the storage code and stated error.
  std::string v1 = ak::serialize_table(t);
  v1.erase(kStorageOffset, 12);
  v1[8] = 1;
  const ak::KernelTable old = ak::parse_table(with_crc(v1), "v1");
  EXPECT_EQ(old.spec.storage, ak::ValueStorage::f64);
  EXPECT_EQ(old.values, t.values);
}

// Resumable tabulation: an interrupted run leaves its completed slices in the journal (here: the
// journal of a full run cut in the middle of its third record, as a crash mid-write leaves it);
// the rerun takes the two complete slices, recomputes the rest, and the table equals an
// uninterrupted run bit for bit. A journal of another configuration is refused.
TEST(KernelTable, ResumesFromAPartialJournal) {
  ak::TableSpec s = small_spec();
  s.times = {0.5, 1.0, 1.5, 2.0};
  s.threads = 2;
  const auto dir = std::filesystem::temp_directory_path() / ("seakeep_acv_journal_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string journal = (dir / "t.kst.partial").string();
  std::filesystem::remove(journal);
  std::size_t resumed = 99;
  const ak::KernelTable full = ak::generate_table_resumable(s, journal, {}, &resumed);
  EXPECT_EQ(resumed, 0u);
  EXPECT_EQ(ak::serialize_table(full), ak::serialize_table(ak::generate_table(s)));
  // Cut the journal inside its third slice record.
  const auto records = ak::open_journal(s, journal);
  ASSERT_EQ(records.size(), 4u);
  std::ifstream in(journal, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::size_t header = bytes.size();
  for (const auto& r : records) header -= 28 + 8 * r.values.size();
  const std::size_t cut = header + 28 + 8 * records[0].values.size() + 28 + 8 * records[1].values.size() + 100;
  std::filesystem::resize_file(journal, cut);
  const ak::KernelTable again = ak::generate_table_resumable(s, journal, {}, &resumed);
  EXPECT_EQ(resumed, 2u);
  EXPECT_EQ(ak::serialize_table(again), ak::serialize_table(full));
  EXPECT_EQ(ak::open_journal(s, journal).size(), 4u);  // the torn record was dropped, the rest appended

  ak::TableSpec other = s;
  other.tol = 1e-6;
  try {
    ak::generate_table_resumable(other, journal);
    ADD_FAILURE() << "a journal of another configuration was accepted";
  } catch (const seakeep::core::InputError& e) {
    EXPECT_EQ(e.field(), "configuration");
  }
  std::filesystem::remove_all(dir);
}
