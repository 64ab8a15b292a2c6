// A hull mesh file (STL, OBJ, OFF) as the command line and case files use it: read with units and
// axis options, checked, sliced into stations; the reader's notes go to standard error.
#pragma once

#include <string>

#include "seakeep/hullgen/hull.hpp"
#include "seakeep/hullgen/mesh.hpp"

namespace seakeep::cli {

struct MeshSource {
  double unit_scale = 1.0;  // metres per file unit (hullgen::length_unit_scale)
  std::string up = "auto";  // auto (refuse a Y-up look), z, y (convert a Y-up export)
  int stations = 101;       // slicing stations, refined towards the ends
};

hullgen::UpAxis up_axis(const std::string& up, const std::string& where);
// Reads and checks the mesh, printing "seakeep: note: ..." lines for what was found or fixed.
hullgen::TriangleMesh read_hull_mesh(const std::string& path, const MeshSource& source);
// The mesh's stations (hullgen::slice_mesh), notes printed as above.
hullgen::Hull mesh_hull(const hullgen::TriangleMesh& mesh, const MeshSource& source);

}  // namespace seakeep::cli
