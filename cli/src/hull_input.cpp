#include "hull_input.hpp"

#include <CLI/CLI.hpp>

#include "seakeep/hullgen/offsets_file.hpp"
#include "seakeep/hullgen/mesh_export.hpp"
#include "seakeep/hullgen/offsets_io.hpp"

namespace seakeep::cli {

void HullInput::add_options(CLI::App* command) {
  app = command;
  command->add_option("file", file, "Hull offsets (long CSV x,z,y, native .offsets, PDSTRIP sections) or mesh (STL, OBJ, OFF)")
      ->required();
  command->add_option("--format", format, "auto (extension, then first line), csv, offsets, pdstrip (default auto)");
  command->add_option("--units", units, "Length unit of the file: m, mm, cm, ft, in (default m, or the file's own)");
  command->add_option("--up", mesh.up, "Mesh vertical axis: auto (refuse a Y-up look), z, y (convert a Y-up export)");
}

bool HullInput::is_mesh() const { return hullgen::is_mesh_file(file); }

hullgen::TriangleMesh HullInput::read_mesh() const {
  if (!is_mesh()) return hullgen::hull_to_mesh(read());
  MeshSource m = mesh;
  m.unit_scale = hullgen::length_unit_scale(units);
  return read_hull_mesh(file, m);
}

hullgen::Hull HullInput::read(hullgen::TriangleMesh* mesh_out) const {
  if (is_mesh()) {
    MeshSource m = mesh;
    m.unit_scale = hullgen::length_unit_scale(units);
    hullgen::TriangleMesh t = read_hull_mesh(file, m);
    hullgen::Hull hull = mesh_hull(t, m);
    if (mesh_out) *mesh_out = std::move(t);
    return hull;
  }
  hullgen::OffsetsReadOptions o;
  o.format = hullgen::offsets_format(format);
  if (app && app->count("--units")) o.unit_scale = hullgen::length_unit_scale(units);
  return hullgen::read_offsets_file(file, o);
}

}  // namespace seakeep::cli
