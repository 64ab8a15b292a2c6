// The native and PDSTRIP offsets readers (hullgen/native_offsets.hpp, pdstrip_offsets.hpp),
// format detection, and demihull pairs in the hydrostatics (exact for a pair of boxes).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "seakeep/core/error.hpp"
#include "seakeep/hullgen/demihull_pair.hpp"
#include "seakeep/hullgen/hydrostatics.hpp"
#include "seakeep/hullgen/native_offsets.hpp"
#include "seakeep/hullgen/offsets_file.hpp"
#include "seakeep/hullgen/pdstrip_offsets.hpp"

using namespace seakeep;
using namespace seakeep::hullgen;

namespace {

std::string native_error(const std::string& text, std::optional<double> scale = {}) {
  std::istringstream in(text);
  try {
    parse_native_offsets(in, "h.offsets", scale);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string pdstrip_error(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_pdstrip_sections(in, "geomet.out");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

// A box section half-breadth b from the keel at z = 0 to the top at z = t, PDSTRIP symmetric.
std::string pdstrip_box(const std::vector<double>& xs, double b, double t) {
  std::ostringstream out;
  out << xs.size() << " T " << t << "\n";
  for (double x : xs) out << x << " 3 0\n0 " << b << " " << b << "\n0 0 " << t << "\n";
  return out.str();
}

}  // namespace

TEST(NativeOffsets, RoundTripOfAGeneratedHull) {
  WigleyParameters p;
  p.stations = 11;
  p.points = 8;
  const Hull hull = wigley_hull(p);
  std::istringstream in(format_native_offsets(hull));
  const Hull back = parse_native_offsets(in, "w.offsets");
  ASSERT_EQ(back.stations.size(), hull.stations.size());
  for (std::size_t i = 0; i < hull.stations.size(); ++i) {
    ASSERT_EQ(back.stations[i].points.size(), hull.stations[i].points.size());
    EXPECT_NEAR(back.stations[i].x, hull.stations[i].x, 1e-10);
    for (std::size_t j = 0; j < hull.stations[i].points.size(); ++j) {
      EXPECT_NEAR(back.stations[i].points[j].y, hull.stations[i].points[j].y, 1e-10);
      EXPECT_NEAR(back.stations[i].points[j].z, hull.stations[i].points[j].z, 1e-10);
    }
  }
}

TEST(NativeOffsets, UnitsAxesKeelRiseAndChinesAreConvertedAtTheBoundary) {
  // mm, x measured aft, z from a datum 100 mm above the baseline; station at 0 mm has its keel
  // raised to z = 200 (file) -> 0.3 m above the baseline.
  const std::string text =
      "seakeep-offsets 1\n# a hard-chine section\nunits mm\nx-axis aft\nz-datum 100\n"
      "station 0 keel 200\n400 500 chine\n900 600\n"
      "station 2000\n-100 0\n-100 400\n300 500 chine\n900 600\n";
  std::istringstream in(text);
  const Hull h = parse_native_offsets(in, "c.offsets");
  ASSERT_EQ(h.stations.size(), 2u);
  // x aft -> forward: the 2000 mm station is the aftmost at x = -2 m.
  EXPECT_DOUBLE_EQ(h.stations[0].x, -2.0);
  EXPECT_DOUBLE_EQ(h.stations[1].x, 0.0);
  const Station& aft = h.stations[0];
  ASSERT_EQ(aft.points.size(), 4u);
  EXPECT_DOUBLE_EQ(aft.points[0].z, 0.0);  // -100 + 100 mm datum
  EXPECT_DOUBLE_EQ(aft.points[1].y, 0.4);
  EXPECT_TRUE(aft.points[2].chine);
  EXPECT_DOUBLE_EQ(aft.points[3].z, 1.0);
  const Station& fwd = h.stations[1];
  ASSERT_EQ(fwd.points.size(), 3u);  // keel point inserted on the centreline
  EXPECT_DOUBLE_EQ(fwd.points[0].y, 0.0);
  EXPECT_DOUBLE_EQ(fwd.points[0].z, 0.3);
  EXPECT_TRUE(fwd.points[1].chine);
  EXPECT_FALSE(fwd.points[2].chine);
  // The option's unit applies to a file without a units line, and must agree with one that has it.
  std::istringstream ft("seakeep-offsets 1\nstation 0\n0 0\n1 1\nstation 1\n0 0\n1 1\n");
  EXPECT_DOUBLE_EQ(parse_native_offsets(ft, "ft.offsets", 0.3048).stations[1].x, 0.3048);
  EXPECT_EQ(native_error("seakeep-offsets 1\nunits m\nstation 0\n0 0\n1 1\nstation 1\n0 0\n1 1\n", 1e-3),
            "h.offsets: field 'units': the file states its units and the option gives different ones");
}

TEST(NativeOffsets, BadInputNamesFileLineAndField) {
  const std::string head = "seakeep-offsets 1\n";
  EXPECT_EQ(native_error(head + "station 1\n0 0\n1 1\nstation 0.5\n0 0\n1 1\n"),
            "h.offsets:5: field 'x': value 0.5 does not increase from the previous station's 1 (non-monotone stations)");
  EXPECT_EQ(native_error(head + "station 0\n0 0\n1 -1\nstation 1\n0 0\n1 1\n"),
            "h.offsets:4: field 'y': value -1: negative half-breadth");
  EXPECT_EQ(native_error(head + "station 0\n0 0\nnan 1\n"), "h.offsets:4: field 'z': 'nan' is not a finite number");
  EXPECT_EQ(native_error(head + "station 0 keel 0.5\n0.2 1\nstation 1\n0 0\n1 1\n"),
            "h.offsets:3: field 'z': value 0.2 lies below the station's keel 0.5");
  EXPECT_EQ(native_error(head + "station 0\n0 0\n1 1\n0.5 1\nstation 1\n0 0\n1 1\n"),
            "h.offsets:5: field 'z': value 0.5 is below the previous point's 1: points must run from keel to deck");
  EXPECT_EQ(native_error(head + "station 0\n0 0\n1 1\nstation 1\n"),
            "h.offsets:5: field 'station': station x = 1 has fewer than 2 points");
  EXPECT_EQ(native_error(head + "draft 1\nstation 0\n"),
            "h.offsets:2: field 'draft': unknown header key (units, x-axis, z-datum, separation, name, station)");
  EXPECT_EQ(native_error("station 0\n0 0\n"),
            "h.offsets:1: field 'header': the first line must be 'seakeep-offsets 1' (native offsets format)");
  EXPECT_EQ(native_error(head + "separation 0.5\nstation 0\n0 0\n1 1\nstation 1\n0 0\n1 1\n"),
            "h.offsets: field 'separation': value 0.5 m is less than the demihull's beam 2 m: the demihulls would overlap");
}

TEST(PdstripSections, BoxSectionsGiveExactHydrostatics) {
  std::istringstream in(pdstrip_box({-5.0, 0.0, 5.0}, 2.0, 1.5));
  const Hull h = parse_pdstrip_sections(in, "box.out");
  const Hydrostatics s = compute_hydrostatics(h, {1.0, 0.0, 0.0}, 1025.0, 0.0);
  EXPECT_NEAR(s.volume, 10.0 * 4.0 * 1.0, 1e-12);
  EXPECT_NEAR(s.kb, 0.5, 1e-12);
  EXPECT_NEAR(s.bmt, 4.0 * 4.0 / 12.0, 1e-12);
  // The same section written asymmetrically (sym F: starboard waterline over the keel to port)
  // and with Fortran's D exponents gives the same hull.
  std::istringstream full(
      "2 .false. 1.5D0\n-1 5 0\n-2 -2 0 2 2\n1.5 0 0 0 1.5\n1 5 0\n-2 -2 0 2 2\n1.5 0 0 0 1.5\n");
  const Hull f = parse_pdstrip_sections(full, "full.out");
  ASSERT_EQ(f.stations[0].points.size(), 3u);
  EXPECT_DOUBLE_EQ(f.stations[0].points[0].y, 0.0);
  EXPECT_DOUBLE_EQ(f.stations[0].points[1].y, 2.0);
  EXPECT_DOUBLE_EQ(f.stations[0].points[2].z, 1.5);
}

TEST(PdstripSections, BadInputNamesFileLineAndField) {
  EXPECT_EQ(pdstrip_error("2 T 1\n0 2 1 1\n0 1\n0 1\n1 2 0\n0 1\n0 1\n"),
            "geomet.out:2: field 'ngap': sections with gaps (several pieces) are not supported: give one demihull "
            "with a separation in the native offsets format");
  EXPECT_EQ(pdstrip_error("2 T 1\n1 2 0\n0 1\n0 1\n0 2 0\n0 1\n0 1\n"),
            "geomet.out:5: field 'x': value 0 does not increase from the previous station's 1 (non-monotone stations)");
  EXPECT_EQ(pdstrip_error("2 T 1\n0 2 0\n0 -1\n0 1\n1 2 0\n0 1\n0 1\n"),
            "geomet.out:3: field 'y': value -1: negative half-breadth");
  EXPECT_EQ(pdstrip_error("2 T 1\n0 2 0\n0 NaN\n0 1\n"), "geomet.out:3: field 'y': 'NaN' is not a finite number");
  EXPECT_EQ(pdstrip_error("2 maybe 1\n"), "geomet.out:1: field 'sym': 'maybe' is not a logical (T or F)");
  EXPECT_EQ(pdstrip_error("2 T 1\n0 2 0\n0 1\n0 1\n"), "geomet.out:4: field 'x': the file ends before this value");
  EXPECT_EQ(pdstrip_error("2 F 1\n0 3 0\n-1 0 2\n1 0 1\n1 3 0\n-1 0 1\n1 0 1\n"),
            "geomet.out:3: field 'y': asymmetric section at x = 0 (point 1 does not mirror point 3): seakeep sections are symmetric");
}

TEST(OffsetsFile, FormatIsDetectedFromExtensionOrFirstLine) {
  EXPECT_EQ(detect_offsets_format("a.csv", ""), OffsetsFormat::LongCsv);
  EXPECT_EQ(detect_offsets_format("a.offsets", ""), OffsetsFormat::Native);
  EXPECT_EQ(detect_offsets_format("a.txt", "# comment\nseakeep-offsets 1\n"), OffsetsFormat::Native);
  EXPECT_EQ(detect_offsets_format("geomet.out", "  21  true  2.2500\n"), OffsetsFormat::Pdstrip);
  EXPECT_EQ(detect_offsets_format("table", "x,z,y\n0,0,0\n"), OffsetsFormat::LongCsv);
  EXPECT_THROW(detect_offsets_format("mystery", "hello world\n"), core::InputError);
  const Hull box = parse_offsets_text(pdstrip_box({0.0, 1.0}, 1.0, 1.0), "sections.dat");
  EXPECT_EQ(box.stations.size(), 2u);
}

TEST(DemihullPair, HydrostaticsOfTwoBoxesAreExact) {
  // Two boxes L x b x T at centreplanes y = +-s/2: V = 2 L b T, Awp = 2 L b,
  // I_T = 2 (L b^3 / 12 + L b (s/2)^2) (parallel axes), I_L = 2 b L^3 / 12.
  const double l = 12.0, b = 2.0, t = 0.8, s = 7.0;
  Hull pair = barge_hull({l, b, 2.0, 5});
  pair.demihull_separation = s;
  const Hydrostatics h = compute_hydrostatics(pair, {t, 0.0, 0.0}, 1025.0, 1.0);
  const double v = 2.0 * l * b * t;
  EXPECT_NEAR(h.volume, v, 1e-12);
  EXPECT_NEAR(h.waterplane_area, 2.0 * l * b, 1e-12);
  EXPECT_NEAR(h.bmt, 2.0 * (l * b * b * b / 12.0 + l * b * 0.25 * s * s) / v, 1e-12);
  EXPECT_NEAR(h.bml, 2.0 * b * l * l * l / 12.0 / v, 1e-12);
  const auto c = restoring_matrix(pair, {t, 0.0, 0.0}, 1025.0, 9.81, 1.0, 0.0);
  EXPECT_NEAR(c(2, 2), 1025.0 * 9.81 * 2.0 * l * b, 1e-6);
  EXPECT_NEAR(c(3, 3), 1025.0 * 9.81 * v * h.gmt, 1e-6);
  EXPECT_NEAR(c(4, 4), 1025.0 * 9.81 * (2.0 * b * l * l * l / 12.0 + v * (0.5 * t - 1.0)), 1e-6);
  // Equilibrium of the pair returns the draft that floats the displacement of both hulls.
  const FloatingPosition f = solve_equilibrium(pair, 1025.0 * v, 0.0, 1025.0, 0.0);
  EXPECT_NEAR(f.draft, t, 1e-9);
  EXPECT_NEAR(f.trim, 0.0, 1e-12);
  // The generated Wigley catamaran doubles the demihull's volume.
  WigleyParameters w;
  const Hull cat = wigley_catamaran({w, 1.0});
  EXPECT_NEAR(compute_hydrostatics(cat, {w.draft, 0.0, 0.0}, 1000.0, 0.0).volume,
              2.0 * compute_hydrostatics(wigley_hull(w), {w.draft, 0.0, 0.0}, 1000.0, 0.0).volume, 1e-14);
  EXPECT_THROW(wigley_catamaran({w, 0.2}), core::InputError);  // closer than the demihull beam
}
