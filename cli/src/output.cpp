#include "output.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "seakeep/core/atomic_file.hpp"

namespace seakeep::cli {

std::string csv_number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

void emit(const std::string& path, const std::string& content) {
  if (path.empty() || path == "-") {
    std::cout << content << std::flush;
    return;
  }
  core::write_file_atomically(path, content);
}

void progress_bar(std::size_t done, std::size_t total, const std::string& label) {
  const std::size_t width = 40;
  const std::size_t filled = total ? width * std::min(done, total) / total : width;
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/" << total;
  if (!label.empty()) std::cerr << " " << label;
  std::cerr << std::flush;
  if (done == total) std::cerr << "\n";
}

bool stderr_is_terminal() { return ::isatty(2) != 0; }

}  // namespace seakeep::cli
