#include "progress.hpp"

#include <algorithm>
#include <iostream>
#include <unistd.h>

namespace seakeep::cli {

void progress_bar(std::size_t done, std::size_t total, const std::string& label) {
  const std::size_t width = 40;
  const std::size_t filled = total ? width * std::min(done, total) / total : width;
  std::cerr << '\r' << label << (label.empty() ? "" : " ") << '[' << std::string(filled, '#')
            << std::string(width - filled, ' ') << "] " << done << '/' << total << std::flush;
  if (done == total) std::cerr << '\n';
}

bool stderr_is_terminal() { return ::isatty(2) != 0; }

std::function<void(std::size_t, std::size_t)> terminal_progress(const std::string& label) {
  if (!stderr_is_terminal()) return {};
  return [label](std::size_t done, std::size_t total) { progress_bar(done, total, label); };
}

}  // namespace seakeep::cli
