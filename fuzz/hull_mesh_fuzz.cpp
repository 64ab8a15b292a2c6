// libFuzzer target for the hull mesh readers (hullgen/mesh.hpp: STL ASCII/binary, OBJ, OFF through
// CGAL, then the topology, orientation and axis checks) and, for an accepted small mesh, slicing
// and direct hydrostatics. Each input is tried as all three formats. Anything but
// core::InputError is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "seakeep/core/error.hpp"
#include "seakeep/hullgen/hydrostatics.hpp"
#include "seakeep/hullgen/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seakeep::hullgen;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const MeshFormat f : {MeshFormat::stl, MeshFormat::obj, MeshFormat::off}) {
    std::istringstream in(text);
    try {
      const TriangleMesh mesh = parse_mesh(in, f, "fuzz", {});
      if (mesh.triangles.size() > 4000) continue;
      double top = 0.0;
      for (const Vertex& v : mesh.vertices) top = std::max(top, v[2]);
      MeshSliceOptions opt;
      opt.stations = 5;
      const Hull hull = slice_mesh(mesh, opt);
      compute_hydrostatics(hull, {0.5 * top, 0.0, 0.5 * (hull.x_aft() + hull.x_fore())}, 1025.0, 0.0);
      mesh_hydrostatics(mesh, {0.5 * top, 0.0, 0.0}, 1025.0);
    } catch (const seakeep::core::InputError&) {
    } catch (const seakeep::core::NumericalError&) {
    }
  }
  return 0;
}
