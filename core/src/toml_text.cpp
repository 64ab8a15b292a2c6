#include "seakeep/core/toml_text.hpp"

#include "seakeep/core/error.hpp"

namespace seakeep::core {

void check_toml_ascii(std::string_view text, const std::string& path) {
  long line = 1;
  bool line_start = true, comment_line = false;
  for (const char c : text) {
    if (c == '\n') {
      ++line;
      line_start = true;
      comment_line = false;
      continue;
    }
    if (line_start && c != ' ' && c != '\t') {
      line_start = false;
      comment_line = c == '#';
    }
    if (static_cast<unsigned char>(c) >= 0x80 && !comment_line)
      throw InputError(file_line(path, line), "",
                       "non-ASCII character: seakeep's TOML files are ASCII except on full-line # comments");
  }
}

}  // namespace seakeep::core
