// Output helpers shared by subcommands: numbers in CSV, and writing a result to a file
// (atomically) or to standard output.
#pragma once

#include <cstddef>
#include <string>

namespace seakeep::cli {

// %.10g: enough digits for every quantity seakeep reports, and stable across platforms.
std::string csv_number(double value);
// Writes to `path` atomically, or to standard output when path is empty or "-".
void emit(const std::string& path, const std::string& content);
// A one-line progress bar on standard error ("\r[####    ] done/total label"), ended by a newline
// when done == total. Callers show it only when standard error is a terminal (stderr_is_terminal).
void progress_bar(std::size_t done, std::size_t total, const std::string& label = {});
bool stderr_is_terminal();

}  // namespace seakeep::cli
