// The `seakeep envelope` command (issue 18): bad options and criteria files exit 2 naming the
// option or file, line and key, before any simulation, and leave no output behind; a small SES
// envelope (2 yields x 2 stand-offs x 2 headings, short runs) writes the table, the summary, the
// worst runs' time histories and one figure per yield; a sub-envelope on one thread repeats its rows.
#include <gtest/gtest.h>

#include "cli_runner.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using seakeep::test::run;
using seakeep::test::scratch;

const std::string kCase = std::string(SEAKEEP_EXAMPLES_DIR) + "/ses2000/ses2000.toml";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string envelope(const std::string& options, const fs::path& out) {
  return "envelope " + kCase + " " + options + " -o " + out.string();
}

}  // namespace

TEST(EnvelopeCli, BadOptionsExit2NamingTheOptionAndWriteNothing) {
  const fs::path out = scratch() / "bad_envelope";
  struct Case {
    std::string options, message;
  };
  const std::vector<Case> cases = {
      {"--yields 1,-2 --ranges 2286 --headings 0", "--yields: field 'yield_kt': value -2 must be > 0"},
      {"--yields '' --ranges 2286 --headings 0", "--yields: give at least one value"},
      {"--yields 1 --ranges 2286,0 --headings 0", "--ranges: field 'range': value 0 must be > 0"},
      {"--yields 1 --ranges 2286 --headings ' '", "--headings: give at least one value"},
      {"--yields 1 --ranges 2286 --headings 0,x", "--headings: 'x' is not a finite number"},
      {"--yields 1 --ranges 2286 --headings 0 --speeds -3", "--speeds: field 'speed'"},
      {"--yields 1 --ranges 2286 --headings 0 --dt 0", "--dt: field 'dt'"},
      {"--yields 1 --ranges 2286 --headings 0 --burst-depth 10", "--burst-depth"},
      // 2 kt in 10 m of water is the correlations' shallow regime (seakeep waves explosion)
      {"--yields 1,2 --ranges 2286 --headings 0 --depth 10", "--depth: field 'depth': shallow water for 1 kt"},
  };
  for (const auto& c : cases) {
    const auto r = run(envelope(c.options, out));
    EXPECT_EQ(r.status, 2) << c.options << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.options << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.options;
  }
}

TEST(EnvelopeCli, CriteriaFileErrorsNameFileLineAndKey) {
  const fs::path out = scratch() / "bad_criteria_envelope";
  const fs::path file = write("bad_envelope_criteria.toml", "title = \"x\"\n[roll]\noperability_deg = 8\nsurvival_dg = 20\n");
  const auto r = run(envelope("--yields 1 --ranges 2286 --headings 0 --criteria " + file.string(), out));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":4: field 'roll.survival_dg': unknown key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const fs::path stricter = write("stricter_envelope_criteria.toml", "[heave]\noperability = 2\nsurvival = 1\n");
  const auto s = run(envelope("--yields 1 --ranges 2286 --headings 0 --criteria " + stricter.string(), out));
  EXPECT_EQ(s.status, 2) << s.err;
  EXPECT_NE(s.err.find(stricter.string() + ":1: field 'heave.survival'"), std::string::npos) << s.err;
  const auto missing = run(envelope("--yields 1 --ranges 2286 --headings 0 --criteria /nonexistent.toml", out));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("/nonexistent.toml: cannot be read"), std::string::npos) << missing.err;
}

TEST(EnvelopeCli, SmallSesEnvelope) {
  // 0.5 and 2 kt at 7,500 and 15,000 ft (seed 000 Table 5's extremes), beam and head seas, 50 kt,
  // 2 s runs at 0.25 s from the burst (a given --duration starts there, start_s = 0): the
  // command's files and their consistency, not the physics (the waves arrive after ~70 s; the
  // acceptance runs of issue 18 cover those). A 1 x 1 x 2 sub-envelope on one thread
  // must give the same rows as the 2 x 2 x 2 one on two (any thread count, any matrix).
  const std::string tail = " --headings 90,180 --speeds 25.72222 --duration 2 --dt 0.25";
  const fs::path big = scratch() / "envelope_big", sub = scratch() / "envelope_sub";
  const auto r1 = run(envelope("--yields 0.5,2 --ranges 2286,4572" + tail + " --threads 2", big));
  ASSERT_EQ(r1.status, 0) << r1.err;
  const auto r2 = run(envelope("--yields 2 --ranges 4572" + tail + " --threads 1", sub));
  ASSERT_EQ(r2.status, 0) << r2.err;
  auto data_rows = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#' && line.rfind("yield_kt,", 0) != 0) out.push_back(line);
    return out;
  };
  const auto rows = data_rows(slurp(big / "envelope.csv")), sub_rows = data_rows(slurp(sub / "envelope.csv"));
  ASSERT_EQ(rows.size(), 8u);
  ASSERT_EQ(sub_rows.size(), 2u);
  EXPECT_EQ(rows[6], sub_rows[0]);  // matrix order: yield, stand-off, heading, speed
  EXPECT_EQ(rows[7], sub_rows[1]);
  EXPECT_EQ(rows[0].rfind("0.5,2286,90,25.72222,0,2,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[3].rfind("0.5,4572,180,25.72222,0,2,", 0), 0u) << rows[3];
  const auto j = nlohmann::json::parse(slurp(big / "summary.json"));
  EXPECT_EQ(j["matrix"]["runs"].get<int>(), 8);
  EXPECT_EQ(j["verdicts"]["safe"].get<int>() + j["verdicts"]["operability_exceeded"].get<int>() +
                j["verdicts"]["survival_exceeded"].get<int>(),
            8);
  for (const char* y : {"0.5", "2"}) {
    const std::string history = slurp(big / (std::string("worst_") + y + "kt.csv"));
    EXPECT_EQ(history.rfind("t,", 0), 0u) << y;
    for (const char* column : {",heave,", ",cushion_pressure,", ",wet_deck_clearance,", ",seal_lift_off"})
      EXPECT_NE(history.find(column), std::string::npos) << column;
    EXPECT_TRUE(fs::exists(big / (std::string("safe_standoff_") + y + "kt_U25.72222.svg"))) << y;
    EXPECT_TRUE(fs::exists(big / (std::string("safe_standoff_") + y + "kt_U25.72222.png"))) << y;
  }
  // No staging folder left beside the output.
  for (const auto& e : fs::directory_iterator(scratch()))
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
}
