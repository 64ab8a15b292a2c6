// A comma-separated reader that keeps cells as text (core/csv.hpp reads numbers only): the
// measured-data file and seakeep's own rao.csv carry names and units beside numbers. '#' comment
// lines and blank lines are skipped; every record keeps its 1-based line number.
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace seakeep::compare::detail {

struct TextRecord {
  long line = 0;
  std::string text;                // the whole line, trimmed
  std::vector<std::string> cells;  // trimmed
};

std::string trim(std::string_view text);
std::string lower(std::string text);
std::vector<std::string> split_cells(std::string_view line);

// Every non-blank, non-comment line of `in`, split at commas.
std::vector<TextRecord> read_records(std::istream& in);

// The whole cell as a finite number; throws InputError(where, field, ...) otherwise. "nan" and
// "inf" are refused like any other non-number.
double parse_number(const std::string& cell, const std::string& where, const std::string& field);

// Column index of `name` in `header` (exact match), or npos.
std::size_t find_cell(const std::vector<std::string>& header, const std::string& name);

}  // namespace seakeep::compare::detail
