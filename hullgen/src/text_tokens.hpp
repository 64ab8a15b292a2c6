// Whitespace-separated tokens of a text file with their line numbers, for the offsets readers
// (native and PDSTRIP formats): '#' starts a comment to the end of the line (native format only;
// PDSTRIP files have none), commas separate like blanks (Fortran list-directed input).
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace seakeep::hullgen::detail {

struct Token {
  std::string text;
  long line = 0;
};

struct Line {
  long number = 0;
  std::vector<std::string> words;
};

// Non-empty lines, split into words.
std::vector<Line> read_lines(std::istream& in, bool hash_comments);

// Strict number parsing (the whole word, finite). Throws InputError("source:line", field, ...).
double parse_number(const std::string& word, const std::string& source, long line, const std::string& field);
// A whole number in [minimum, maximum].
long parse_count(const std::string& word, const std::string& source, long line, const std::string& field, long minimum,
                 long maximum);

}  // namespace seakeep::hullgen::detail
