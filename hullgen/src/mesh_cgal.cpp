// CGAL I/O and slicing (kept in this one translation unit so CGAL's compile time stays here).
#include "mesh_cgal.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>

namespace seakeep::hullgen::detail {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
}  // namespace

bool read_soup(std::istream& in, MeshFormat format, PolygonSoup& soup) {
  std::vector<Point> points;
  bool ok = false;
  const auto quiet = CGAL::parameters::verbose(false);
  if (format == MeshFormat::stl) {
    std::vector<std::array<std::size_t, 3>> triangles;
    ok = CGAL::IO::read_STL(in, points, triangles, quiet);
    for (const auto& t : triangles) soup.polygons.push_back({t[0], t[1], t[2]});
  } else if (format == MeshFormat::obj) {
    ok = CGAL::IO::read_OBJ(in, points, soup.polygons, quiet);
  } else {
    ok = CGAL::IO::read_OFF(in, points, soup.polygons, quiet);
  }
  soup.points.reserve(points.size());
  for (const Point& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
  return ok;
}

std::vector<std::vector<Polyline>> slice_at(const TriangleMesh& mesh, const std::vector<double>& xs) {
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  v.reserve(mesh.vertices.size());
  for (const Vertex& p : mesh.vertices) v.push_back(m.add_vertex(Point(p[0], p[1], p[2])));
  for (const auto& t : mesh.triangles) m.add_face(v[t[0]], v[t[1]], v[t[2]]);
  CGAL::Polygon_mesh_slicer<Mesh, Kernel> slicer(m);  // builds its AABB tree once
  std::vector<std::vector<Polyline>> out;
  out.reserve(xs.size());
  for (double x : xs) {
    std::vector<std::vector<Point>> lines;
    slicer(Kernel::Plane_3(1.0, 0.0, 0.0, -x), std::back_inserter(lines));
    std::vector<Polyline> station;
    for (const auto& line : lines) {
      Polyline p;
      p.reserve(line.size());
      for (const Point& q : line) p.push_back({q.x(), q.y(), q.z()});
      station.push_back(std::move(p));
    }
    out.push_back(std::move(station));
  }
  return out;
}

}  // namespace seakeep::hullgen::detail
