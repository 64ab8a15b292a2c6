// Parsing helpers for option values shared by subcommands.
#pragma once

#include <string>
#include <vector>

namespace seakeep::cli {

// "START:STOP:COUNT" -> COUNT values evenly spaced from START to STOP inclusive.
// Throws InputError naming `option` on a malformed text.
std::vector<double> parse_range(const std::string& text, const std::string& option);

// Parses a number the way the CSV reader does (finite, whole text).
double parse_double(const std::string& text, const std::string& option);

}  // namespace seakeep::cli
