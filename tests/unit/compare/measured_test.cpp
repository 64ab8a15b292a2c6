// The measured-data reader (compare/measured.hpp, format seakeep-measured 1 of docs/compare.md):
// the shipped Journee (1992) file is read as documented, and malformed files are refused with the
// file, line and field named.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "seakeep/compare/measured.hpp"
#include "seakeep/core/error.hpp"

using namespace seakeep::compare;

namespace {

const char* kHead =
    "# a test\n"
    "@format = seakeep-measured 1\n"
    "@length = 3.0 m\n"
    "@g = 9.81\n";

MeasuredFile parse(const std::string& text) {
  std::istringstream in(text);
  return parse_measured(in, "m.csv");
}

// Parses `text`, expects an InputError at "m.csv:<line>" (line 0: no line) naming `field`.
void expect_refused(const std::string& text, long line, const std::string& field, const std::string& words) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const seakeep::core::InputError& e) {
    EXPECT_EQ(e.where(), line > 0 ? "m.csv:" + std::to_string(line) : std::string("m.csv")) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(CompareMeasured, ReadsTheShippedJourneeFile) {
  const MeasuredFile f = read_measured_file(std::string(SEAKEEP_EXAMPLES_DIR) + "/journee/wigley3_journee1992.csv");
  EXPECT_EQ(f.meta.case_name, "Wigley III");
  EXPECT_DOUBLE_EQ(f.meta.dims.length, 3.0);
  EXPECT_DOUBLE_EQ(f.meta.dims.g, 9.81);
  EXPECT_DOUBLE_EQ(f.meta.dims.volume, 0.078);
  EXPECT_EQ(f.meta.notes.size(), 3u);
  // heave at Fn 0, 0.2, 0.3; pitch at Fn 0; x3, x5, a33, b33 at Fn 0.3; b55 at Fn 0.2, 0.3, 0.4
  ASSERT_EQ(f.curves.size(), 11u);
  const MeasuredCurve& heave03 = f.curves[3];
  EXPECT_EQ(heave03.column, "heave[m/m]");
  EXPECT_NEAR(heave03.froude, 0.3, 1e-15);
  EXPECT_NEAR(heave03.speed, 0.3 * std::sqrt(9.81 * 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(heave03.heading, 3.14159265358979323846);
  ASSERT_EQ(heave03.points.size(), 4u);
  EXPECT_DOUBLE_EQ(heave03.points[1].x, 1.384);
  EXPECT_DOUBLE_EQ(heave03.points[1].value, 1.11);
  const MeasuredCurve& a33 = f.curves[6];
  EXPECT_EQ(a33.quantity.name(), "a33");
  EXPECT_EQ(a33.x_kind, XKind::OmegaENd);
  EXPECT_EQ(a33.norm, Norm::NdRhoV);
  EXPECT_EQ(a33.points.size(), 5u);
}

TEST(CompareMeasured, SpeedsInKnotsPhasesAndSeveralHeadings) {
  const MeasuredFile f = parse(std::string(kHead) +
                               "speed[kn],heading,omega[rad/s],pitch[deg/m],pitch_phase[deg_lag]\n"
                               "2,180,2.0,5.0,10\n2,180,2.5,6.0,\n2,150,2.0,4.0,20\n");
  ASSERT_EQ(f.curves.size(), 2u);
  EXPECT_NEAR(f.curves[0].speed, 2.0 * 1852.0 / 3600.0, 1e-15);  // 1 kn = 1852 m/h
  EXPECT_EQ(f.curves[0].phase_norm, PhaseNorm::DegLag);
  ASSERT_TRUE(f.curves[0].points[0].phase.has_value());
  EXPECT_FALSE(f.curves[0].points[1].phase.has_value());
  EXPECT_NEAR(f.curves[1].heading, 150.0 * 3.14159265358979323846 / 180.0, 1e-15);
  const MeasuredFile p = parse(std::string(kHead) + "froude,heading,period,relative_vertical_motion@2[m/m]\n0.1,180,1.5,1.2\n");
  EXPECT_EQ(p.curves[0].quantity.family, Family::Point);
  EXPECT_EQ(p.curves[0].quantity.name(), "relative_vertical_motion@2");
  expect_refused(std::string(kHead) + "froude,heading,period,vertical_acceleration@0[g/m]\n", 5, "vertical_acceleration@0[g/m]",
                 "unknown column");
}

TEST(CompareMeasured, MalformedFilesAreRefusedWithLineAndField) {
  const std::string h = kHead;  // lines 1-4
  expect_refused(h, 0, "header", "no header");
  expect_refused("@length = 3\nfroude,heading,omega,heave[m/m]\n0,180,1,1\n", 0, "@format", "seakeep-measured 1");
  expect_refused("@format = seakeep-measured 1\nfroude,heading,omega,heave[m/m]\n0,180,1,1\n", 0, "@length", "missing");
  expect_refused(h + "@length2 = 3\n", 5, "@length2", "unknown metadata key");
  expect_refused(h + "@rho = 1000 slug/ft^3\nfroude,heading,omega,heave[m/m]\n", 5, "@rho", "unknown unit");
  expect_refused(h + "froude,heading,omega,heave[cm/m]\n0,180,1,1\n", 5, "heave[cm/m]", "unknown unit or normalisation");
  expect_refused(h + "froude,heading,omega,pitch[per_k]\n0,180,1,1\n", 5, "pitch[per_k]", "per_k_zeta");
  expect_refused(h + "froude,heading,omega[Hz],heave[m/m]\n0,180,1,1\n", 5, "omega[Hz]", "unknown unit");
  expect_refused(h + "froude,heading,omega,heave\n0,180,1,1\n", 5, "heave", "names its normalisation");
  expect_refused(h + "froude,heading,omega,wobble[m/m]\n0,180,1,1\n", 5, "wobble[m/m]", "unknown column");
  expect_refused(h + "froude,heading,heave[m/m]\n0,180,1\n", 5, "header", "no abscissa");
  expect_refused(h + "heading,omega,heave[m/m]\n180,1,1\n", 5, "froude", "exactly one");
  expect_refused(h + "froude,omega,heave[m/m]\n0,1,1\n", 5, "heading", "@heading");
  expect_refused(h + "froude,heading,omega,heave[m/m],heave[m/m]\n", 5, "heave[m/m]", "repeats");
  expect_refused(h + "froude,heading,omega,a33_phase[deg_lead],a33[si]\n", 5, "a33_phase[deg_lead]", "no phase");
  expect_refused(h + "froude,heading,omega,pitch[rad/m],heave_phase[deg_lead]\n", 5, "heave_phase[deg_lead]", "amplitude column");
  expect_refused(h + "froude,heading,omega,heave[m/m]\n0,180,1,nan\n", 6, "heave[m/m]", "not a finite number");
  expect_refused(h + "froude,heading,omega,heave[m/m]\n0,180,1,inf\n", 6, "heave[m/m]", "not a finite number");
  expect_refused(h + "froude,heading,omega,heave[m/m]\n0,180,1\n", 6, "row", "3 cells");
  expect_refused(h + "froude,heading,omega,heave[m/m]\n0,180,1,1\n0,180,2,1\n0,180,1.5,1\n", 8, "omega", "monotone");
  expect_refused(h + "froude,heading,omega,heave[m/m]\n0,180,1,1\n0,180,1,1.1\n", 7, "omega", "monotone");
  expect_refused(h + "froude,heading,omega,heave[m/m]\n0,180,-1,1\n", 6, "omega", "> 0");
  expect_refused(h + "froude,heading,omega,heave[m/m]\n0,180,1,-0.5\n", 6, "heave[m/m]", ">= 0");
  expect_refused(h + "froude,heading,omega,period,heave[m/m]\n0,180,1,6,1\n", 6, "period", "one abscissa");
  expect_refused(h + "froude,heading,omega,heave[m/m],heave_phase[deg_lead]\n0,180,1,,10\n", 6, "heave_phase[deg_lead]",
                 "without its amplitude");
  expect_refused(h + "froude,heading,omega,heave[m/m]\n0,180,1,1\n@g = 9.8\n", 7, "@g = 9.8", "after the header");
  expect_refused(h + "froude,heading,omega,heave[m/m]\n0,400,1,1\n", 6, "heading", "must lie in");
  expect_refused(h + "froude,heading,omega,heave[m/m]\n", 0, "rows", "no measured value");
}
