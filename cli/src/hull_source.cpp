#include "hull_source.hpp"

#include <iostream>

#include "seakeep/core/error.hpp"

namespace seakeep::cli {

hullgen::UpAxis up_axis(const std::string& up, const std::string& where) {
  if (up == "auto") return hullgen::UpAxis::automatic;
  if (up == "z") return hullgen::UpAxis::z;
  if (up == "y") return hullgen::UpAxis::y;
  throw core::InputError(where, "up", "'" + up + "' is not auto, z or y");
}

hullgen::TriangleMesh read_hull_mesh(const std::string& path, const MeshSource& source) {
  hullgen::MeshReport report;
  hullgen::TriangleMesh mesh =
      hullgen::read_mesh(path, {source.unit_scale, up_axis(source.up, "--up")}, &report);
  for (const auto& n : report.notes) std::cerr << "seakeep: note: " << path << ": " << n << "\n";
  return mesh;
}

hullgen::Hull mesh_hull(const hullgen::TriangleMesh& mesh, const MeshSource& source) {
  hullgen::MeshSliceOptions options;
  options.stations = source.stations;
  std::vector<std::string> notes;
  hullgen::Hull hull = hullgen::slice_mesh(mesh, options, &notes);
  for (const auto& n : notes) std::cerr << "seakeep: note: " << mesh.name << ": " << n << "\n";
  return hull;
}

}  // namespace seakeep::cli
