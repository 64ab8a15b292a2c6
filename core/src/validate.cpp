#include "seakeep/core/validate.hpp"

#include <charconv>
#include <cmath>

#include "seakeep/core/error.hpp"

namespace seakeep::core::check {

std::string number(double value) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

namespace {
[[noreturn]] void fail(double value, std::string_view field, std::string_view where, std::string_view rule) {
  throw InputError(std::string(where), std::string(field),
                   "value " + number(value) + " " + std::string(rule));
}
}  // namespace

void finite(double value, std::string_view field, std::string_view where) {
  if (!std::isfinite(value)) fail(value, field, where, "is not a finite number");
}

void positive(double value, std::string_view field, std::string_view where) {
  finite(value, field, where);
  if (!(value > 0.0)) fail(value, field, where, "must be > 0");
}

void non_negative(double value, std::string_view field, std::string_view where) {
  finite(value, field, where);
  if (!(value >= 0.0)) fail(value, field, where, "must be >= 0");
}

void at_most(double value, double limit, std::string_view field, std::string_view where) {
  finite(value, field, where);
  if (!(value <= limit)) fail(value, field, where, "must be <= " + number(limit));
}

void in_range(double value, double lo, double hi, std::string_view field, std::string_view where) {
  finite(value, field, where);
  if (!(value >= lo && value <= hi))
    fail(value, field, where, "must lie in [" + number(lo) + ", " + number(hi) + "]");
}

void positive_count(long value, long minimum, std::string_view field, std::string_view where) {
  if (value < minimum)
    throw InputError(std::string(where), std::string(field),
                     "value " + std::to_string(value) + " must be >= " + std::to_string(minimum));
}

}  // namespace seakeep::core::check
