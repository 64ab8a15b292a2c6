// Inputs outside the range where the theory or its numerics hold (issue 21, "Wrong results with
// exit 0" and "Unbounded work"): refused with exit 2 and the field and the limit named, never a
// table holding NaN or infinity with exit 0. The cases are the reproducers of the issue.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using seakeep::test::run;
using seakeep::test::scratch;

// Wigley hull III of Journee (1992), L = 3 m, B = 0.3 m, T = 0.1875 m; {LOADING} and
// {CONDITIONS} are replaced by each test.
const std::string kWigley = R"([hull]
generator = "wigley"
length = 3.0
beam = 0.3
draft = 0.1875
stations = 21
[loading]
draft = 0.1875
{LOADING}
[conditions]
{CONDITIONS}
[sections]
segments = 16
[strip]
frequencies = 16
)";

std::string wigley(const std::string& loading, const std::string& conditions, const std::string& extra = "") {
  std::string t = kWigley;
  t.replace(t.find("{LOADING}"), 9, loading.empty() ? "kg = 0.17\ngyration = [0.12, 0.75, 0.75]" : loading);
  t.replace(t.find("{CONDITIONS}"), 12, conditions.empty() ? "speeds = [0.0]\nheadings = [180.0]\nomega = [3.0, 5.0]" : conditions);
  return t + extra;
}

fs::path write_case(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

// `seakeep rao` on `text`: the exit status is `status`, stderr holds every piece of `expect`,
// and no table is written.
void expect_rao_refusal(const std::string& name, const std::string& text, int status, std::initializer_list<const char*> expect) {
  const fs::path out = scratch() / ("out_" + name);
  fs::remove_all(out);
  const auto r = run("rao " + write_case(name + ".toml", text).string() + " -o " + out.string());
  EXPECT_EQ(r.status, status) << name << ": " << r.err;
  for (const char* e : expect) EXPECT_NE(r.err.find(e), std::string::npos) << name << ": expected '" << e << "' in\n" << r.err;
  EXPECT_FALSE(fs::exists(out / "rao.csv")) << name;
}

// A wave shorter than two section segments (k ds > pi, Nyquist) cannot be resolved by the
// close-fit solver: omega = 100 rad/s gives lambda = 6.2 mm against ds = (0.15 + 0.1875)/16 =
// 21 mm; lambda/L = 1e-6 gives 3 micrometres. Before the fix both wrote NaN coefficients, exit 0.
TEST(RaoValidity, FrequenciesTheSegmentsCannotResolveAreRefused) {
  expect_rao_refusal("omega_100", wigley("", "speeds = [0.0, 1.085]\nheadings = [180.0]\nomega = [100.0]"), 2,
                     {"conditions.omega", "omega = 100 rad/s", "sqrt(pi g N/(B/2 + T))", "[sections] segments"});
  // The refusal names the key the frequencies came from, at its line (issue 21: it always said
  // conditions.omega).
  expect_rao_refusal("lambda_tiny", wigley("", "speeds = [0.0]\nheadings = [180.0]\nlambda_over_L = [1e-6, 1.0]"), 2,
                     {"lambda_tiny.toml:", "conditions.lambda_over_L", "segments"});
  expect_rao_refusal("periods_tiny", wigley("", "speeds = [0.0]\nheadings = [180.0]\nperiods = [0.01]"), 2,
                     {"periods_tiny.toml:", "conditions.periods", "segments"});
  // The limit itself: sqrt(pi g 16/(0.15 + 0.1875)) = 38.2 rad/s passes at 30 rad/s.
  const fs::path out = scratch() / "out_omega_30";
  const auto ok = run("rao " + write_case("omega_30.toml", wigley("", "speeds = [0.0]\nheadings = [180.0]\nomega = [30.0]")).string() +
                      " -o " + out.string());
  EXPECT_EQ(ok.status, 0) << ok.err;
}

// Deep-water waves need a depth over half the wavelength, and no ocean is deeper than 11 km:
// period 1e300 s (omega 6e-300 rad/s) wrote NaN motions with exit 0.
TEST(RaoValidity, WavesLongerThanTheDeepWaterLimitAreRefused) {
  expect_rao_refusal("periods_huge", wigley("", "speeds = [0.0, 1.0]\nheadings = [180.0]\nperiods = [1e300]"), 2,
                     {"conditions.periods", "limited to 1e+05 m"});
}

// kg or a radius of gyration of 1e308 m gave all-zero motions (infinite inertia or restoring)
// with exit 0; more than 100 hull lengths is refused.
TEST(RaoValidity, LoadingBeyondAHundredHullLengthsIsRefused) {
  expect_rao_refusal("gyr_huge", wigley("kg = 0.17\ngyration = [1e308, 1e308, 1e308]", ""), 2,
                     {"gyr_huge.toml:", "loading.gyration", "100 hull lengths"});
  expect_rao_refusal("kg_huge", wigley("kg = 1e308\ngyration = [0.12, 0.75, 0.75]", ""), 2, {"loading.kg", "100 hull lengths"});
}

// A wave amplitude of 1e300 m with Ikeda's roll damping gave NaN roll damping and zero motions.
TEST(RaoValidity, AbsurdWaveAmplitudeIsRefused) {
  expect_rao_refusal("wave_amp_huge",
                     wigley("", "speeds = [0.0]\nheadings = [180.0, 135.0]\nomega = [3.0, 5.0]\nwave_amplitude = 1e300", "[damping]\nikeda = true\n"),
                     2, {"conditions.wave_amplitude", "100 m"});
}

// `seakeep section2d` refuses what it cannot resolve (before the fix: NaN rows marked
// energy_check=ok, exit 0). Limit: k ds <= pi with ds = girth/N; a semicircle of R = 1 m on 32
// segments has ds = (pi/2)/32 = 0.0491 m, so omega <= sqrt(pi g/ds) = 25.1 rad/s.
TEST(Section2dValidity, UnresolvableFrequencyIsRefused) {
  for (const char* args : {"--shape semicircle --radius 1 --omega 1000", "--shape semicircle --radius 1 --omega 26",
                           "--shape semicircle --radius 1000 --omega 1"}) {  // R = 1000: k ds = 5.0
    const auto r = run(std::string("section2d ") + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_NE(r.err.find("sqrt(pi g N/girth)"), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
  const auto ok = run("section2d --shape semicircle --radius 1 --omega 25");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("\n25,"), std::string::npos) << ok.out;
}

// --radius 1e308 overflowed the contour length into a signed segment count (UB); offsets of
// 1e300 m gave NaN rows marked ok. Sizes above 10 km are refused with the limit named.
TEST(Section2dValidity, AbsurdSizesAreRefused) {
  const auto huge = run("section2d --shape semicircle --radius 1e308 --omega 1");
  EXPECT_EQ(huge.status, 2) << huge.out;
  EXPECT_NE(huge.err.find("--radius"), std::string::npos) << huge.err;
  EXPECT_NE(huge.err.find("10000 m"), std::string::npos) << huge.err;
  const fs::path offsets = write_case("huge3.csv", "y,z\n0,-1e300\n0.7e300,-0.7e300\n1e300,0\n");
  const auto scaled = run("section2d --offsets " + offsets.string() + " --omega 1");
  EXPECT_EQ(scaled.status, 2) << scaled.out;
  EXPECT_NE(scaled.err.find("--offsets"), std::string::npos) << scaled.err;
  const auto big = run("section2d --shape rectangle --beam 2e4 --draft 1 --omega 1");
  EXPECT_EQ(big.status, 2) << big.out;
  EXPECT_NE(big.err.find("--beam"), std::string::npos) << big.err;
}

// Unbounded work: 100000 segments per half section (a dense 1e5 x 1e5 complex solve) hung; the
// limit is 1024 (strip::kMaxSegments), named in the message, for section2d and [sections].
TEST(Section2dValidity, SegmentCountAboveTheLimitIsRefused) {
  const auto r = run("section2d --shape semicircle --radius 1 --segments 100000 --omega 1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.err.find("limit of 1024"), std::string::npos) << r.err;
  std::string text = wigley("", "");
  text.replace(text.find("segments = 16"), 13, "segments = 1000000");
  expect_rao_refusal("sections_seg_huge", text, 2, {"sections_seg_huge.toml:", "sections.segments", "limit of 1024"});
}

// `seakeep kernel`: parameters outside the ranges the methods are accurate and bounded in
// (acv_kernel/kernel_params.hpp, docs/acv_kernel_table.md "Parameter ranges"). Before the fix:
// depth 1e308 overflowed the fft grid size into a heap-buffer-overflow and a table with |KS| up
// to 8.1e5 (the kernel's maximum is about 1.4); alpha 1e10 gave KS = -272277 (true ~1.27), alpha
// 1e308 the same with error 0; beta, t 1e6 and rx 1e308 hung.
TEST(KernelValidity, ParametersOutsideTheAccurateRangeAreRefused) {
  const std::string base = "kernel eval --depth 1 --alpha 5 --beta 0.5 --t 1 --rx 0 --ry 0";
  struct Bad {
    std::string from, to, field, limit;
  };
  const Bad bad[] = {{"--alpha 5", "--alpha 1e10", "'alpha'", "above 100"},   {"--alpha 5", "--alpha 1e308", "'alpha'", "above 100"},
                     {"--beta 0.5", "--beta 1e6", "'beta'", "above 10,"},    {"--t 1", "--t 1e6", "'t'", "above 1000"},
                     {"--rx 0", "--rx 1e308", "'rx'", "above 200"},          {"--depth 1", "--depth 1e308", "'depth'", "depth = inf"}};
  for (const Bad& b : bad) {
    std::string args = base;
    args.replace(args.find(b.from), b.from.size(), b.to);
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_NE(r.err.find(b.field), std::string::npos) << args << ": " << r.err;
    EXPECT_NE(r.err.find(b.limit), std::string::npos) << args << ": " << r.err;
  }
  // At the alpha limit the series still gives the sharp-patch value, 1.26729 (measured; the
  // direct and fft methods agree to 1e-9 there).
  const auto ok = run("kernel eval --depth 1 --alpha 100 --beta 0.5 --t 1 --rx 0 --ry 0");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_NEAR(std::stod(ok.out.substr(ok.out.rfind(',') + 1)), 1.26729, 1e-5) << ok.out;
}

// kernel tabulate: the reproducers' configurations (depth 1e308, alpha 1e308, beta 1e6) and an fft
// slice over the grid limit are refused with the field and limit named, and no table is written.
TEST(KernelValidity, TabulateRefusesWithTheLimitNamed) {
  const std::string grids = "method = \"fft\"\ntimes = [0.5, 1.0]\nrx = { start = 0.0, stop = 5.0, step = 0.1 }\n"
                            "ry = { start = 0.0, stop = 1.0, step = 0.1 }\n";
  const std::pair<std::string, std::string> cases[] = {
      {"depth = 1e308\nalpha = 5.0\nbeta = 0.5\n", "field 'depth'"},
      {"depth = 1.0\nalpha = 1e308\nbeta = 0.5\n", "field 'alpha'"},
      {"depth = 1.0\nalpha = 5.0\nbeta = 1e6\n", "field 'beta'"},
      {"depth = 1000.0\nalpha = 5.0\nbeta = 0.5\n", "use method series"}};  // fft grid over 2^20 points per axis
  int i = 0;
  for (const auto& [params, expect] : cases) {
    const fs::path table = scratch() / ("table_" + std::to_string(++i) + ".bin");
    const auto r = run("kernel tabulate " + write_case("kernel_" + std::to_string(i) + ".toml", params + grids).string() + " -o " + table.string());
    EXPECT_EQ(r.status, 2) << params << r.out;
    EXPECT_NE(r.err.find(expect), std::string::npos) << params << ": " << r.err;
    EXPECT_FALSE(fs::exists(table)) << params;
  }
}

// `timeseries --rao-dir` over tables computed at 180 deg only: --heading 90 or --spreading used the
// head-sea RAOs with exit 0; docs/waves.md promises a refusal (no extrapolation in heading).
TEST(TimeseriesValidity, HeadingsTheTablesDoNotHoldAreRefused) {
  const fs::path dir = scratch() / "head_only_rao";
  fs::remove_all(dir);
  const auto rao = run("rao " + write_case("head_only.toml", wigley("", "speeds = [0.0]\nheadings = [180.0]\nomega = [2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0]")).string() +
                       " -o " + dir.string());
  ASSERT_EQ(rao.status, 0) << rao.err;
  const std::string common = "timeseries --rao-dir " + dir.string() + " --sea jonswap --hs 0.05 --tp 1.6 --duration 10 --dt 0.1 ";
  for (const char* extra : {"--heading 90", "--spreading cos-2s:10"}) {
    const fs::path out = scratch() / "ts_head_only.csv";
    fs::remove(out);
    const auto r = run(common + extra + " -o " + out.string());
    EXPECT_EQ(r.status, 2) << extra << ": " << r.err;
    EXPECT_NE(r.err.find("the tables hold 180 deg only"), std::string::npos) << extra << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << extra;
  }
  const auto ok = run(common + "--heading 180 -o " + (scratch() / "ts_head_ok.csv").string());
  EXPECT_EQ(ok.status, 0) << ok.err;
}

// Validity warnings per condition (issue 21): a 100 x 20 x 10 m barge has B33 < 0 above omega
// 2.1 rad/s (irregular frequencies of the rectangle; the issue measured B33 down to -2084); Fn 1.5
// is beyond strip theory's Fn <= 0.4 (Salvesen, Tuck & Faltinsen 1970). Both were silent.
TEST(RaoValidity, NegativeDampingAndHighFroudeAreFlaggedPerCondition) {
  const fs::path barge = scratch() / "barge_out";
  fs::remove_all(barge);
  const auto b = run("rao " + write_case("barge.toml", R"([hull]
generator = "barge"
length = 100.0
beam = 20.0
depth = 15.0
[loading]
draft = 10.0
kg = 7.0
gyration = [7.0, 25.0, 25.0]
[conditions]
speeds = [0.0]
headings = [180.0]
omega = [0.5, 1.0, 2.2, 2.4, 2.6]
)").string() + " -o " + barge.string());
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.err.find("warning: negative hull damping"), std::string::npos) << b.err;
  std::ifstream json(barge / "hydrostatics.json");
  const std::string j((std::istreambuf_iterator<char>(json)), {});
  EXPECT_NE(j.find("\"condition_flags\""), std::string::npos);
  EXPECT_NE(j.find("negative_damping"), std::string::npos) << j;

  const fs::path fast = scratch() / "fn15_out";
  fs::remove_all(fast);
  const auto f = run("rao " + write_case("fn15.toml", wigley("", "froude = [0.2, 1.5]\nheadings = [180.0]\nomega = [3.0, 4.0]")).string() +
                     " -o " + fast.string());
  ASSERT_EQ(f.status, 0) << f.err;
  // Fn 1.5 on L = 3 m: U = 8.14 m/s; 2 of the 4 conditions (Fn 0.2 is within the range).
  EXPECT_NE(f.err.find("Froude number up to 1.5 (L = 3 m) in 2 of 4 conditions"), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("Fn <= 0.4"), std::string::npos) << f.err;
  std::ifstream fj(fast / "hydrostatics.json");
  const std::string fs_json((std::istreambuf_iterator<char>(fj)), {});
  EXPECT_NE(fs_json.find("froude_beyond_strip_theory"), std::string::npos) << fs_json;
}

// Absurd geometry (issue 21), silently accepted before: a Wigley a2 of 1e10 (half-breadth 3.7e8 m;
// (1 - xi^2)(1 + a2 xi^2) stays within [0, 1] only for -1 <= a2 <= 1), bilge keels at x = 10..20 m
// on a 3 m hull (the keel term silently 0), `hull mesh --draft` above the deck, and Hs 1e308.
TEST(GeometryValidity, AbsurdGeometryIsRefusedNamingTheField) {
  const auto a2 = run("hull generate wigley --a2 1e10");
  EXPECT_EQ(a2.status, 2);
  EXPECT_NE(a2.err.find("'a2'"), std::string::npos) << a2.err;
  EXPECT_NE(a2.err.find("[-1, 1]"), std::string::npos) << a2.err;
  EXPECT_EQ(run("hull generate wigley --a2 1").status, 0);  // the limit itself: half-breadth B/2 at most

  expect_rao_refusal("bk_outside", wigley("", "", "[damping]\nikeda = true\nbilge_keel_breadth = 0.01\nbilge_keel_x = [10.0, 20.0]\n"), 2,
                     {"damping.bilge_keel_x", "not within the hull, x from -1.5 to 1.5 m"});

  const fs::path stl = scratch() / "wigley_for_mesh.stl";
  ASSERT_EQ(run("hull generate wigley -o " + stl.string()).status, 0);
  const fs::path wet = scratch() / "wet.stl";
  const auto deck = run("hull mesh " + stl.string() + " --draft 10 -o " + wet.string());
  EXPECT_EQ(deck.status, 2);
  EXPECT_NE(deck.err.find("above the deck"), std::string::npos) << deck.err;
  EXPECT_FALSE(fs::exists(wet));
  EXPECT_EQ(run("hull mesh " + stl.string() + " --draft 0.1 -o " + wet.string()).status, 0);

  const auto hs = run("waves spectrum --type jonswap --hs 1e308 --tp 10");
  EXPECT_EQ(hs.status, 2) << hs.out.substr(0, 200);
  EXPECT_NE(hs.err.find("--hs"), std::string::npos) << hs.err;
  EXPECT_NE(hs.err.find("100"), std::string::npos) << hs.err;
}

// Unbounded work (issue 21): inputs that are not regular files (/dev/zero read without end) and
// station or point counts of 1e7 (memory exhausted) are refused with the limit named.
TEST(UnboundedWork, DevicesAndHugeCountsAreRefused) {
  const auto dev = run("rao /dev/zero -o " + (scratch() / "dev_out").string());
  EXPECT_EQ(dev.status, 2);
  EXPECT_NE(dev.err.find("not a regular file"), std::string::npos) << dev.err;
  expect_rao_refusal("offsets_devzero",
                     "[hull]\noffsets = \"/dev/zero\"\n[loading]\ndraft = 0.1875\nkg = 0.17\ngyration = [0.12, 0.75, 0.75]\n"
                     "[conditions]\nspeeds = [0.0]\nheadings = [180.0]\nomega = [3.0]\n",
                     2, {"offsets_devzero.toml:2", "hull.offsets", "/dev/zero", "not a regular file"});
  const fs::path curves = write_case("curves.csv", "x,area,beam,draft\n-1,0.1,0.5,0.3\n0,0.12,0.6,0.3\n1,0.1,0.5,0.3\n");
  for (const std::string args : {std::string("hull generate wigley --stations 10000000"), "hull generate lewis --points 10000000 --curves " + curves.string(),
                           std::string("hull generate barge --length 10 --beam 2 --depth 1 --stations 100000000")}) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    // Named by the option given (issue 21: the message named the library's field "stations").
    EXPECT_NE(r.err.find(args.find("--points") != std::string::npos ? "--points" : "--stations"), std::string::npos) << args << ": " << r.err;
    EXPECT_NE(r.err.find("5000"), std::string::npos) << args << ": " << r.err;
  }
}

}  // namespace
