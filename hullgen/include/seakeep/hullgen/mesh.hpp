// Triangle meshes of a hull (STL, OBJ, OFF): reading with the checks panel-code users need (open
// mesh, flipped or inconsistent normals, Y-up exports), slicing at stations into the same Station
// form the offsets use, hydrostatics directly from the closed surface, and panel-mesh export.
// Hull axes as in hull.hpp: x forward from the file's origin, y to port, z up; after reading, z is
// measured from the mesh's lowest point (the baseline), so drafts mean the same as for offsets.
#pragma once

#include <array>
#include <istream>
#include <string>
#include <vector>

#include "seakeep/hullgen/hull.hpp"
#include "seakeep/hullgen/sections.hpp"

namespace seakeep::hullgen {

using Vertex = std::array<double, 3>;  // x, y, z [m]

struct TriangleMesh {
  std::string name;                         // source, for messages
  std::vector<Vertex> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside (outward normals)
};

enum class MeshFormat { stl, obj, off };
enum class UpAxis { automatic, z, y };  // y: a Y-up export, converted by (x, y, z) -> (x, -z, y)

struct MeshReadOptions {
  double unit_scale = 1.0;          // metres per file unit (offsets_io.hpp length_unit_scale)
  UpAxis up = UpAxis::automatic;    // automatic: refuse a mesh that looks Y-up, naming the option
};

// What reading found and did; every entry of `notes` is a sentence for the user.
struct MeshReport {
  std::size_t triangles = 0, vertices = 0;
  std::size_t border_edges = 0;        // edges with one triangle (accepted only in one plane z = const)
  bool open_top = false;               // open along one horizontal plane: a wetted-surface mesh
  double open_top_z = 0.0;             // that plane, above the baseline [m]
  bool flipped = false;                // inward normals (negative enclosed volume), reversed on reading
  bool converted_y_up = false;
  double baseline_file_z = 0.0;        // file z (after units and axes) of the lowest point
  std::vector<std::string> notes;
};

// Format from the file name's extension (.stl, .obj, .off; any case); throws InputError otherwise.
MeshFormat mesh_format(const std::string& path);
bool is_mesh_file(const std::string& path);

// Reads through CGAL's polygon-soup readers and checks the mesh. Refused with InputError naming
// `source` and the reason: unreadable or empty file, non-triangular faces that cannot be split,
// non-finite coordinates, indices out of range, degenerate mesh, non-manifold or inconsistently
// oriented edges, open mesh (border edges not all in one horizontal plane), Y-up look without
// --up, a hull not symmetric about y = 0. Flipped (inward) normals are reversed with a note.
TriangleMesh parse_mesh(std::istream& in, MeshFormat format, const std::string& source,
                        const MeshReadOptions& options, MeshReport* report = nullptr);
TriangleMesh read_mesh(const std::string& path, const MeshReadOptions& options, MeshReport* report = nullptr);

// The checks of parse_mesh on a mesh already in memory (units and axes already applied); fixes
// flipped normals and shifts z to the baseline in place.
void check_mesh(TriangleMesh& mesh, UpAxis up, MeshReport& report);

// Oriented volume enclosed by the mesh [m^3] (divergence theorem; an open top is closed by its
// plane): positive for outward normals.
double enclosed_volume(const TriangleMesh& mesh, double lid_z);

struct MeshSliceOptions {
  int stations = 101;               // from the aft to the forward end, refined towards both
  std::vector<double> x;            // explicit station positions (then `stations` is ignored)
};

// Cuts the mesh at stations (CGAL::Polygon_mesh_slicer) into half sections keel to deck (port
// half, y >= 0). Where a station cuts several loops, the loop crossing the centreplane is the
// hull and the others (appendages) are dropped with a note; with no such loop (a multihull) the
// mesh is refused. End stations are moved 1e-6 L inside the mesh so a transom keeps its finite
// section. Re-entrant sections (z not monotone, e.g. a bulb) are refused.
Hull slice_mesh(const TriangleMesh& mesh, const MeshSliceOptions& options, std::vector<std::string>* notes = nullptr);

// Hydrostatics directly from the mesh: the part below the waterplane z = position.waterline_z(x)
// by the divergence theorem (the waterplane lid adds nothing to volume and moment integrals
// whose field vanishes on it; waterplane integrals are minus the projections of the wetted
// surface). Fills volume, displacement, lcb, kb, vcb, waterplane_area, lcf, it, il, bmt, bml.
struct MeshHydrostatics {
  double volume = 0.0, displacement = 0.0, lcb = 0.0, kb = 0.0, vcb = 0.0;
  double waterplane_area = 0.0, lcf = 0.0, it = 0.0, il = 0.0, bmt = 0.0, bml = 0.0;
  double wetted_area = 0.0;
};
MeshHydrostatics mesh_hydrostatics(const TriangleMesh& mesh, const FloatingPosition& position, double rho);

// The triangles below the waterplane, clipped at it (the wetted surface), in the same axes.
TriangleMesh wetted_surface(const TriangleMesh& mesh, const FloatingPosition& position);

// A closed triangle mesh lofted through the stations of a hull (both sides, deck, and transom
// faces at ends of finite width), for export and for mesh round trips. Stations with the same
// number of points are joined point by point; otherwise each is resampled by arc length.
TriangleMesh hull_to_mesh(const Hull& hull);

}  // namespace seakeep::hullgen
