// The report of compare/report.hpp: tables in three formats that agree with the metrics, one
// SVG and one PNG per curve, and report.html that headless Chromium renders with its tables and
// images (skipped only when chromium is not installed).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "seakeep/compare/report.hpp"
#include "synthetic.hpp"

using namespace seakeep;
using namespace seakeep::compare;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  static const fs::path dir = [] {
    auto d = fs::temp_directory_path() / ("seakeep_compare_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<CaseComparison> synthetic_cases() {
  std::istringstream in(
      "@format = seakeep-measured 1\n@case = Synthetic SDOF\n@length = 3 m\n@g = 9.81\n"
      "froude,heading,omega,heave[m/m],heave_phase[deg_lead],pitch[rad/m]\n"
      "0,180,0.6,1.4,-2,0.4\n0,180,0.8,2.9,-10,0.8\n0,180,0.9,3.6,-20,1.1\n0,180,1.0,4.6,-85,1.5\n0,180,1.1,2.6,-150,0.7\n"
      "0,180,1.3,0.8,-170,0.25\n");
  const MeasuredFile m = parse_measured(in, "synthetic.csv");
  return {compare_case(m, test::synthetic_prediction(), {})};
}

bool have_chromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

}  // namespace

TEST(CompareReport, TablesAgreeWithTheMetricsAndEveryCurveHasItsFigures) {
  const auto cases = synthetic_cases();
  const fs::path dir = scratch() / "report";
  write_report(cases, dir.string(), "synthetic");
  const auto& metrics = cases[0].metrics;
  ASSERT_EQ(metrics.size(), 2u);
  const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  ASSERT_EQ(j["cases"][0]["curves"].size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& c = j["cases"][0]["curves"][k];
    EXPECT_DOUBLE_EQ(c["rms_error_rel"].get<double>(), metrics[k].rms_error_rel);
    EXPECT_DOUBLE_EQ(c["max_error_rel"].get<double>(), metrics[k].max_error_rel);
    const std::string stem = plot_stem(cases[0], k);
    for (const char* ext : {".svg", ".png"}) {
      const fs::path figure = dir / "plots" / (stem + ext);
      ASSERT_TRUE(fs::exists(figure)) << figure;
      EXPECT_GT(fs::file_size(figure), 10000u) << figure;
    }
    const std::string svg = slurp(dir / "plots" / (stem + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos);
  }
  EXPECT_EQ(slurp(dir / "plots" / (plot_stem(cases[0], 0) + ".png")).substr(1, 3), "PNG");
  EXPECT_TRUE(j["cases"][0]["curves"][0]["phase_rms_error_deg"].is_number());
  EXPECT_TRUE(j["cases"][0]["curves"][1]["phase_rms_error_deg"].is_null());
  // CSV: header plus one line per curve; Markdown: a table row per curve.
  std::istringstream csv(slurp(dir / "summary.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(csv, line))
    if (!line.empty() && line[0] != '#') ++rows;
  EXPECT_EQ(rows, 3);
  const std::string md = slurp(dir / "summary.md");
  EXPECT_NE(md.find("| heave | Fn 0.000, μ 180° |"), std::string::npos) << md;
  EXPECT_NE(md.find("| pitch | Fn 0.000, μ 180° |"), std::string::npos) << md;
  EXPECT_FALSE(fs::exists(dir / (".staging." + std::to_string(::getpid()))));
}

TEST(CompareReport, HeadlessChromiumRendersThePageWithItsTablesAndImages) {
  if (!have_chromium()) GTEST_SKIP() << "chromium is not installed";
  const auto cases = synthetic_cases();
  const fs::path dir = scratch() / "rendered";
  write_report(cases, dir.string(), "synthetic");
  const std::string flags = "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir=" +
                            (scratch() / "chromium_profile").string() + " --window-size=1200,1600 ";
  const std::string page = "file://" + fs::absolute(dir / "report.html").string();
  // One launch: the DOM after loading, and a screenshot of the first 1200 x 1600 px.
  const fs::path dom_file = scratch() / "dom.html", shot = scratch() / "report.png";
  ASSERT_EQ(std::system((flags + "--screenshot=" + shot.string() + " --dump-dom " + page + " >" + dom_file.string() +
                         " 2>/dev/null").c_str()),
            0);
  // The summary table with a row per curve, one image per curve.
  const std::string dom = slurp(dom_file);
  EXPECT_NE(dom.find("<table class=\"summary\">"), std::string::npos);
  std::size_t images = 0;
  for (auto at = dom.find("<img src=\"plots/"); at != std::string::npos; at = dom.find("<img src=\"plots/", at + 1)) ++images;
  EXPECT_EQ(images, 2u);
  EXPECT_NE(dom.find(">heave</a>"), std::string::npos);
  // Not blank: this chromium's 1200 x 1600 screenshot of an empty page is 8.9 kB, of a heading and
  // a line of text 12 kB (measured 2026-12-16, Chromium 156); the figures bring it over 100 kB.
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_GT(fs::file_size(shot), 100000u) << "report screenshot looks blank";
}
