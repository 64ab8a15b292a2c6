// The hull-file options shared by the `seakeep hull` subcommands (FILE, --format, --units) and
// reading the file they name (hullgen/offsets_file.hpp; docs/hull_formats.md).
#pragma once

#include <string>

#include "seakeep/hullgen/hull.hpp"

namespace CLI {
class App;
}

namespace seakeep::cli {

struct HullInput {
  std::string file, units = "m", format = "auto";
  const CLI::App* app = nullptr;

  // Adds the positional FILE and --format, --units to `command`.
  void add_options(CLI::App* command);
  // Reads the file; --units only overrides when given (a native file may state its own).
  hullgen::Hull read() const;
};

}  // namespace seakeep::cli
