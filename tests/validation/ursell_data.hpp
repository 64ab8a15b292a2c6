// Reader for tests/validation/data/semicircle_heave_sway_ursell_multipole.csv (Ursell 1949
// multipole solution; header of the file states the method and accuracy).
#pragma once

#include <string>
#include <vector>

#include "seakeep/core/csv.hpp"

namespace seakeep::test {

struct UrsellRow {
  double kr;        // omega^2 R / g
  double a33p, b33p, a22p, b22p;  // a / (rho pi R^2 / 2), b / (rho pi R^2 / 2 omega)
  double abar3, abar2;
};

inline std::vector<UrsellRow> ursell_semicircle() {
  const auto table = core::read_csv_file(std::string(SEAKEEP_VALIDATION_DATA_DIR) +
                                         "/semicircle_heave_sway_ursell_multipole.csv");
  std::vector<UrsellRow> rows;
  const auto kr = table.column("kr"), a33 = table.column("a33p"), b33 = table.column("b33p"),
             a22 = table.column("a22p"), b22 = table.column("b22p"), ab3 = table.column("abar3"),
             ab2 = table.column("abar2");
  for (const auto& r : table.rows)
    rows.push_back({r.values[kr], r.values[a33], r.values[b33], r.values[a22], r.values[b22], r.values[ab3], r.values[ab2]});
  return rows;
}

}  // namespace seakeep::test
