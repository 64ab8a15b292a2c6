// The hull-file options shared by the `seakeep hull` subcommands (FILE, --format, --units) and
// reading the file they name (hullgen/offsets_file.hpp; docs/hull_formats.md).
#pragma once

#include <string>

#include "hull_source.hpp"
#include "seakeep/hullgen/hull.hpp"
#include "seakeep/hullgen/mesh.hpp"

namespace CLI {
class App;
}

namespace seakeep::cli {

struct HullInput {
  std::string file, units = "m", format = "auto";
  MeshSource mesh;  // for STL, OBJ, OFF files (hull_source.hpp)
  const CLI::App* app = nullptr;

  // Adds the positional FILE and --format, --units, --up to `command`.
  void add_options(CLI::App* command);
  bool is_mesh() const;
  // Offsets: read; --units only overrides when given (a native file may state its own). Meshes:
  // read, checked and sliced at mesh.stations; `mesh_out` receives the checked mesh.
  hullgen::Hull read(hullgen::TriangleMesh* mesh_out = nullptr) const;
  // The hull as a closed triangle mesh: a mesh file as read and checked, offsets lofted.
  hullgen::TriangleMesh read_mesh() const;
};

}  // namespace seakeep::cli
