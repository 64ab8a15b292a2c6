#include "text_tokens.hpp"

#include <charconv>
#include <cmath>

#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::hullgen::detail {

std::vector<Line> read_lines(std::istream& in, bool hash_comments) {
  std::vector<Line> lines;
  std::string text;
  long number = 0;
  while (std::getline(in, text)) {
    ++number;
    if (hash_comments) text = text.substr(0, text.find('#'));
    Line line{number, {}};
    std::string word;
    for (char c : text) {
      if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
        if (!word.empty()) line.words.push_back(std::move(word));
        word.clear();
      } else {
        word.push_back(c);
      }
    }
    if (!word.empty()) line.words.push_back(std::move(word));
    if (!line.words.empty()) lines.push_back(std::move(line));
  }
  return lines;
}

double parse_number(const std::string& word, const std::string& source, long line, const std::string& field) {
  // Fortran writes exponents as 1.0D+03; accept D as E.
  std::string w = word;
  for (char& c : w)
    if (c == 'd' || c == 'D') c = 'e';
  const char* first = w.data();
  const char* last = w.data() + w.size();
  if (first != last && *first == '+') ++first;
  double value = 0.0;
  auto [end, ec] = std::from_chars(first, last, value);
  const std::string where = core::file_line(source, line);
  if (w.empty() || ec != std::errc() || end != last) throw core::InputError(where, field, "'" + word + "' is not a number");
  if (!std::isfinite(value)) throw core::InputError(where, field, "'" + word + "' is not a finite number");
  return value;
}

long parse_count(const std::string& word, const std::string& source, long line, const std::string& field, long minimum,
                 long maximum) {
  const double v = parse_number(word, source, line, field);
  if (v != std::floor(v) || v < static_cast<double>(minimum) || v > static_cast<double>(maximum))
    throw core::InputError(core::file_line(source, line), field,
                           "value " + word + " must be a whole number in [" + std::to_string(minimum) + ", " +
                               std::to_string(maximum) + "]");
  return static_cast<long>(v);
}

}  // namespace seakeep::hullgen::detail
