// Small validation helpers for options structs and parsed input (STYLE.md item 4): each check
// throws InputError naming where (file:line or option), the field, its value and the rule broken.
#pragma once

#include <string>
#include <string_view>

namespace seakeep::core::check {

void finite(double value, std::string_view field, std::string_view where = {});
void positive(double value, std::string_view field, std::string_view where = {});
void non_negative(double value, std::string_view field, std::string_view where = {});
void at_most(double value, double limit, std::string_view field, std::string_view where = {});
void in_range(double value, double lo, double hi, std::string_view field, std::string_view where = {});
void positive_count(long value, long minimum, std::string_view field, std::string_view where = {});

// Shortest round-trip text of a double for messages.
std::string number(double value);

}  // namespace seakeep::core::check
