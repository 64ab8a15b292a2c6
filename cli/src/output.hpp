// Output helpers shared by subcommands: numbers in CSV, and writing a result to a file
// (atomically) or to standard output.
#pragma once

#include <string>

namespace seakeep::cli {

// %.10g: enough digits for every quantity seakeep reports, and stable across platforms.
std::string csv_number(double value);
// Writes to `path` atomically, or to standard output when path is empty or "-".
void emit(const std::string& path, const std::string& content);


}  // namespace seakeep::cli
