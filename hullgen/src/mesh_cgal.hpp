// The only CGAL-facing interface of hullgen (implemented in mesh_cgal.cpp, the one translation
// unit that includes CGAL): polygon-soup reading and plane slicing, with plain types on both sides.
#pragma once

#include <cstddef>
#include <istream>
#include <vector>

#include "seakeep/hullgen/mesh.hpp"

namespace seakeep::hullgen::detail {

struct PolygonSoup {
  std::vector<Vertex> points;
  std::vector<std::vector<std::size_t>> polygons;
};

// CGAL::IO::read_STL (ASCII or binary), read_OBJ or read_OFF into a soup; false when CGAL refuses.
bool read_soup(std::istream& in, MeshFormat format, PolygonSoup& soup);

// For every x, the polylines where the plane x = const cuts the (checked, manifold) mesh
// (CGAL::Polygon_mesh_slicer); a closed polyline repeats its first point at the end.
using Polyline = std::vector<Vertex>;
std::vector<std::vector<Polyline>> slice_at(const TriangleMesh& mesh, const std::vector<double>& xs);

}  // namespace seakeep::hullgen::detail
