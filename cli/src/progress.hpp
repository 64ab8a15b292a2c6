// A progress bar on standard error for long jobs, shown only when standard error is a terminal.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace seakeep::cli {

// Redraws "label [#####     ] done/total" in place; a newline when done == total.
void progress_bar(std::size_t done, std::size_t total, const std::string& label = "");

// Whether standard error is a terminal (progress bars are shown only then).
bool stderr_is_terminal();

// progress_bar with `label` when standard error is a terminal, an empty function otherwise.
std::function<void(std::size_t, std::size_t)> terminal_progress(const std::string& label = "");

}  // namespace seakeep::cli
