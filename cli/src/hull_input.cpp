#include "hull_input.hpp"

#include <CLI/CLI.hpp>

#include "seakeep/hullgen/offsets_file.hpp"
#include "seakeep/hullgen/offsets_io.hpp"

namespace seakeep::cli {

void HullInput::add_options(CLI::App* command) {
  app = command;
  command->add_option("file", file, "Hull offsets: long CSV x,z,y, native .offsets, or PDSTRIP sections")->required();
  command->add_option("--format", format, "auto (extension, then first line), csv, offsets, pdstrip (default auto)");
  command->add_option("--units", units, "Length unit of the file: m, mm, cm, ft, in (default m, or the file's own)");
}

hullgen::Hull HullInput::read() const {
  hullgen::OffsetsReadOptions o;
  o.format = hullgen::offsets_format(format);
  if (app && app->count("--units")) o.unit_scale = hullgen::length_unit_scale(units);
  return hullgen::read_offsets_file(file, o);
}

}  // namespace seakeep::cli
