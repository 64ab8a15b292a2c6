// Error types shared by every part. The CLI's main() is the only place that catches them and maps
// them to exit codes (InputError -> 2, NumericalError -> 3, anything else -> 1).
#pragma once

#include <stdexcept>
#include <string>

namespace seakeep::core {

// Bad user input: a file, a command-line option or a value that breaks a physical rule.
// `where` names the file and line (or the option), `field` the column, key or parameter.
class InputError : public std::runtime_error {
 public:
  InputError(std::string where, std::string field, const std::string& message);
  const std::string& where() const noexcept { return where_; }
  const std::string& field() const noexcept { return field_; }

 private:
  std::string where_;
  std::string field_;
};

// A numerical method that could not reach its stated accuracy (series cap, no convergence).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "file:line" for messages; line 0 means the whole file.
std::string file_line(const std::string& file, long line);

}  // namespace seakeep::core
