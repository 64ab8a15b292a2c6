// Convergence of the Frank schemes on the semicircle against Ursell's multipole solution
// (tests/validation/data/semicircle_heave_sway_ursell_multipole.csv): the largest relative error
// over omega^2 R / g in [0.1, 1.5] of a33, b33, a22, b22 for N = 8 ... 128 segments per half
// section, plain and default schemes. Prints a Markdown table (docs/frank.md quotes it).
//   ./build/bench/frank_convergence tests/validation/data/semicircle_heave_sway_ursell_multipole.csv
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/csv.hpp"
#include "seakeep/strip/frank.hpp"

int main(int argc, char** argv) {
  using namespace seakeep;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s URSELL_CSV\n", argv[0]);
    return 2;
  }
  const auto table = core::read_csv_file(argv[1]);
  const auto kr = table.column("kr"), a33 = table.column("a33p"), b33 = table.column("b33p"), a22 = table.column("a22p"),
             b22 = table.column("b22p");
  const double rho = 1025.0, g = 9.80665, m0 = rho * core::kPi / 2.0;
  std::printf("| scheme | N | a33 | b33 | a22 | b22 |\n|---|---|---|---|---|---|\n");
  for (auto scheme : {strip::FrankScheme::Plain, strip::FrankScheme::Default})
    for (int n : {8, 16, 32, 64, 128}) {
      strip::FrankOptions options;
      options.segments = n;
      options.scheme = scheme;
      const strip::FrankSolver solver(strip::semicircle_section(1.0), options);
      double e[4] = {0, 0, 0, 0};
      for (const auto& row : table.rows) {
        const double k = row.values[kr];
        if (k < 0.1 || k > 1.5) continue;
        const double omega = std::sqrt(k * g);
        const auto r = solver.solve(omega);
        e[0] = std::max(e[0], std::abs(r.a33 / m0 / row.values[a33] - 1.0));
        e[1] = std::max(e[1], std::abs(r.b33 / (m0 * omega) / row.values[b33] - 1.0));
        e[2] = std::max(e[2], std::abs(r.a22 / m0 / row.values[a22] - 1.0));
        e[3] = std::max(e[3], std::abs(r.b22 / (m0 * omega) / row.values[b22] - 1.0));
      }
      std::printf("| %s | %d | %.1e | %.1e | %.1e | %.1e |\n", scheme == strip::FrankScheme::Plain ? "plain" : "default", n,
                  e[0], e[1], e[2], e[3]);
    }
  return 0;
}
