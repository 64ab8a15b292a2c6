// A progress bar on standard error for long jobs, shown only when standard error is a terminal.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace seakeep::cli {

// Redraws progress_line in place, timed from the job's first call; a newline when done == total.
void progress_bar(std::size_t done, std::size_t total, const std::string& label = "");
// "label [#####     ] done/total, 12 s, about 36 s left": the time left at the mean rate so far.
std::string progress_line(std::size_t done, std::size_t total, const std::string& label, double elapsed_seconds);
// "42 s", "3 min 12 s", "2 h 05 min".
std::string duration_text(double seconds);

// Whether standard error is a terminal (progress bars are shown only then).
bool stderr_is_terminal();

// progress_bar with `label` when standard error is a terminal, an empty function otherwise.
std::function<void(std::size_t, std::size_t)> terminal_progress(const std::string& label = "");

}  // namespace seakeep::cli
