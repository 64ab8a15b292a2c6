// A small reader for the numeric CSV files seakeep takes as input: '#' comment lines and blank
// lines are skipped, the first other line is the header naming the columns, every later line is a
// row of numbers. Every value keeps its line number so that errors can name file, line and field.
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace seakeep::core {

struct CsvRow {
  long line = 0;               // 1-based line number in the file
  std::vector<double> values;  // one per header column
};

struct CsvTable {
  std::string source;                // file name used in messages
  std::vector<std::string> columns;  // header names, trimmed, lower case
  std::vector<CsvRow> rows;

  // Index of a required column; throws InputError naming the file when it is missing.
  std::size_t column(const std::string& name) const;
  // Index of an optional column, or npos.
  std::size_t find_column(const std::string& name) const;
};

// Parses CSV text; throws InputError(file:line, column name, what is wrong) on a malformed value
// (not a number, NaN or infinity, wrong column count) or a missing header.
CsvTable parse_csv(std::istream& in, const std::string& source);
CsvTable read_csv_file(const std::string& path);

}  // namespace seakeep::core
