#include "text_csv.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "seakeep/core/error.hpp"

namespace seakeep::compare::detail {

std::string trim(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  const auto end = text.find_last_not_of(" \t\r");
  return std::string(text.substr(begin, end - begin + 1));
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::vector<std::string> split_cells(std::string_view line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::vector<TextRecord> read_records(std::istream& in) {
  std::vector<TextRecord> records;
  std::string line;
  long number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    records.push_back({number, content, split_cells(content)});
  }
  return records;
}

double parse_number(const std::string& cell, const std::string& where, const std::string& field) {
  double value = 0.0;
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (first != last && *first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (cell.empty() || ec != std::errc() || end != last)
    throw core::InputError(where, field, "'" + cell + "' is not a number");
  if (!std::isfinite(value)) throw core::InputError(where, field, "'" + cell + "' is not a finite number");
  return value;
}

std::size_t find_cell(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? std::string::npos : static_cast<std::size_t>(it - header.begin());
}

}  // namespace seakeep::compare::detail
