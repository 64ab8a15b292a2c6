// The `seakeep rao` contract (issue "Strip theory and RAOs"): output files and columns, and bad
// case files refused with the key named, exit status 2 and nothing written.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args, std::string& err) {
  const fs::path err_file = fs::temp_directory_path() / "seakeep_rao_err.txt";
  const int status = std::system((std::string(SEAKEEP_CLI_PATH) + " " + args + " 2>" + err_file.string()).c_str());
  std::ifstream in(err_file);
  err.assign(std::istreambuf_iterator<char>(in), {});
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path write_case(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

const char* kGoodCase = R"(
[hull]
generator = "wigley"
stations = 21
[loading]
draft = 0.1875
kg = 0.10
gyration = [0.12, 0.75, 0.75]
[conditions]
speeds = [0.0, 1.0]
headings = [180.0, 90.0]
omega = [3.0, 5.0, 7.0]
[fluid]
rho = 1000.0
[sections]
segments = 16
[strip]
frequencies = 24
)";

}  // namespace

TEST(RaoCli, WritesTheTablesWithTheContractColumns) {
  const fs::path dir = fs::temp_directory_path() / "seakeep_rao_out";
  fs::remove_all(dir);
  std::string err;
  ASSERT_EQ(run("rao " + write_case("good.toml", kGoodCase).string() + " -o " + dir.string(), err), 0) << err;
  for (const char* f : {"rao.csv", "coefficients.csv", "excitation.csv", "hydrostatics.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream rao(dir / "rao.csv");
  std::string header;
  std::getline(rao, header);
  EXPECT_EQ(header.rfind("speed,heading,omega,omega_e,mode,amplitude,phase", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(rao, line);) ++rows;
  EXPECT_EQ(rows, 2 * 2 * 3 * 5);  // speeds x headings x omegas x modes (surge not computed)
}

TEST(RaoCli, BadCaseFilesAreRefusedWithTheKeyNamed) {
  struct Bad {
    std::string from, to, expect;
  };
  const Bad cases[] = {
      {"stations = 21", "stations = 21\ncolour = \"red\"", "hull.colour"},
      {"kg = 0.10\n", "", "loading.kg"},
      {"draft = 0.1875\nkg", "draft = -0.1875\nkg", "loading.draft"},
      {"headings = [180.0, 90.0]", "headings = [3.14159]", "conditions.headings"},
      {"omega = [3.0, 5.0, 7.0]", "omega = [3.0, nan]", "conditions.omega"},
      {"rho = 1000.0", "rho = \"water\"", "fluid.rho"},
  };
  for (const Bad& b : cases) {
    std::string text = kGoodCase;
    text.replace(text.find(b.from), b.from.size(), b.to);
    const fs::path dir = fs::temp_directory_path() / "seakeep_rao_bad";
    fs::remove_all(dir);
    std::string err;
    EXPECT_EQ(run("rao " + write_case("bad.toml", text).string() + " -o " + dir.string(), err), 2) << b.expect;
    EXPECT_NE(err.find(b.expect), std::string::npos) << err;
    EXPECT_NE(err.find("bad.toml:"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir)) << b.expect;
  }
}
