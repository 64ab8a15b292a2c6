#include "progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <unistd.h>

namespace seakeep::cli {

std::string duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  const long m = (s / 60) % 60;
  return std::to_string(s / 3600) + " h " + (m < 10 ? "0" : "") + std::to_string(m) + " min";
}

std::string progress_line(std::size_t done, std::size_t total, const std::string& label, double elapsed) {
  const std::size_t width = 40;
  const std::size_t filled = total ? width * std::min(done, total) / total : width;
  std::string out = label + (label.empty() ? "" : " ") + '[' + std::string(filled, '#') + std::string(width - filled, ' ') +
                    "] " + std::to_string(done) + '/' + std::to_string(total) + ", " + duration_text(elapsed);
  // Remaining at the mean rate so far (done / elapsed), once there is a rate to go by.
  if (done > 0 && done < total && elapsed > 0.0)
    out += ", about " + duration_text(elapsed * static_cast<double>(total - done) / static_cast<double>(done)) + " left";
  return out;
}

void progress_bar(std::size_t done, std::size_t total, const std::string& label) {
  using clock = std::chrono::steady_clock;
  // The clock restarts with each new job: a new label, or a count that starts again.
  static clock::time_point start = clock::now();
  static std::string last_label;
  static std::size_t last_done = 0;
  if (label != last_label || done < last_done || done == 0) {
    start = clock::now();
    last_label = label;
  }
  last_done = done;
  const double elapsed = std::chrono::duration<double>(clock::now() - start).count();
  // "\x1b[K" clears what a longer previous line left.
  std::cerr << '\r' << progress_line(done, total, label, elapsed) << "\x1b[K" << std::flush;
  if (done == total) std::cerr << '\n';
}

bool stderr_is_terminal() { return ::isatty(2) != 0; }

std::function<void(std::size_t, std::size_t)> terminal_progress(const std::string& label) {
  if (!stderr_is_terminal()) return {};
  return [label](std::size_t done, std::size_t total) { progress_bar(done, total, label); };
}

}  // namespace seakeep::cli
