#include "args.hpp"

#include <charconv>
#include <cmath>

#include "seakeep/core/error.hpp"

namespace seakeep::cli {

double parse_double(const std::string& text, const std::string& option) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = first + text.size();
  auto [end, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || end != last || !std::isfinite(value))
    throw core::InputError(option, "", "'" + text + "' is not a finite number");
  return value;
}

std::vector<double> parse_range(const std::string& text, const std::string& option) {
  const auto first = text.find(':');
  const auto second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos)
    throw core::InputError(option, "", "'" + text + "' is not of the form START:STOP:COUNT");
  const double start = parse_double(text.substr(0, first), option);
  const double stop = parse_double(text.substr(first + 1, second - first - 1), option);
  const double count_value = parse_double(text.substr(second + 1), option);
  const long count = std::lround(count_value);
  if (count < 1 || count != count_value || count > 1000000)
    throw core::InputError(option, "COUNT", "'" + text.substr(second + 1) + "' must be a whole number from 1 to 1e6");
  if (count == 1 && start != stop)
    throw core::InputError(option, "COUNT", "a single value needs START = STOP");
  std::vector<double> values;
  for (long i = 0; i < count; ++i)
    values.push_back(count == 1 ? start : start + (stop - start) * static_cast<double>(i) / static_cast<double>(count - 1));
  return values;
}

}  // namespace seakeep::cli
