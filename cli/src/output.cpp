#include "output.hpp"

#include <cstdio>
#include <iostream>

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


}  // namespace seakeep::cli
