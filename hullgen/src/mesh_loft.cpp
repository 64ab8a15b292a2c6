// A closed triangle mesh lofted through a hull's stations: port and starboard sides joined
// point by point between neighbouring stations, the deck across the deck edges, and a transom
// face at an end station of finite width. Vertices on the centreplane are shared by both sides.
#include <algorithm>
#include <cmath>

#include "seakeep/core/error.hpp"
#include "seakeep/hullgen/mesh.hpp"

namespace seakeep::hullgen {

namespace {

// The station's points from the centreline keel, resampled to `count` points equally spaced in
// arc length when `count` differs from its own number of points.
std::vector<OffsetPoint> loft_points(const Station& s, std::size_t count) {
  std::vector<OffsetPoint> p = s.points;
  if (p.front().y > 0.0) p.insert(p.begin(), {0.0, p.front().z});  // flat keel: start on the centreline
  if (p.size() == count) return p;
  std::vector<double> arc{0.0};
  for (std::size_t j = 1; j < p.size(); ++j) arc.push_back(arc.back() + std::hypot(p[j].y - p[j - 1].y, p[j].z - p[j - 1].z));
  std::vector<OffsetPoint> out;
  std::size_t j = 1;
  for (std::size_t k = 0; k < count; ++k) {
    const double a = arc.back() * static_cast<double>(k) / static_cast<double>(count - 1);
    while (j + 1 < p.size() && arc[j] < a) ++j;
    const double f = arc[j] > arc[j - 1] ? std::clamp((a - arc[j - 1]) / (arc[j] - arc[j - 1]), 0.0, 1.0) : 1.0;
    out.push_back({p[j - 1].y + f * (p[j].y - p[j - 1].y), p[j - 1].z + f * (p[j].z - p[j - 1].z)});
  }
  return out;
}

}  // namespace

TriangleMesh hull_to_mesh(const Hull& hull) {
  check_hull(hull, hull.name);
  std::size_t count = hull.stations.front().points.size() + (hull.stations.front().points.front().y > 0.0);
  for (const Station& s : hull.stations) count = std::max(count, s.points.size() + (s.points.front().y > 0.0));
  TriangleMesh mesh;
  mesh.name = hull.name;
  const std::size_t ns = hull.stations.size();
  std::vector<std::vector<int>> port(ns), stbd(ns);
  for (std::size_t i = 0; i < ns; ++i) {
    for (const OffsetPoint& p : loft_points(hull.stations[i], count)) {
      port[i].push_back(static_cast<int>(mesh.vertices.size()));
      mesh.vertices.push_back({hull.stations[i].x, p.y, p.z});
      if (p.y > 0.0) mesh.vertices.push_back({hull.stations[i].x, -p.y, p.z});
      stbd[i].push_back(static_cast<int>(mesh.vertices.size()) - 1);
    }
  }
  auto on_centreplane = [&](int v) { return mesh.vertices[v][1] == 0.0; };
  auto triangle = [&](int a, int b, int c) {
    if (a == b || b == c || a == c) return;
    if (on_centreplane(a) && on_centreplane(b) && on_centreplane(c)) return;  // the two sides would overlap
    mesh.triangles.push_back({a, b, c});
  };
  auto quad = [&](int a, int b, int c, int d) {  // a b c d counter-clockwise seen from outside
    triangle(a, b, c);
    triangle(a, c, d);
  };
  for (std::size_t i = 0; i + 1 < ns; ++i)
    for (std::size_t j = 0; j + 1 < count; ++j) {
      // Port side, outward +y: (x, z) grid ordered (i, j), (i, j+1), (i+1, j+1), (i+1, j).
      quad(port[i][j], port[i][j + 1], port[i + 1][j + 1], port[i + 1][j]);
      quad(stbd[i][j], stbd[i + 1][j], stbd[i + 1][j + 1], stbd[i][j + 1]);
    }
  const std::size_t top = count - 1;
  for (std::size_t i = 0; i + 1 < ns; ++i) quad(port[i][top], stbd[i][top], stbd[i + 1][top], port[i + 1][top]);  // deck, +z
  for (std::size_t j = 0; j + 1 < count; ++j) {
    quad(port[0][j], stbd[0][j], stbd[0][j + 1], port[0][j + 1]);                          // aft end, -x
    quad(port[ns - 1][j], port[ns - 1][j + 1], stbd[ns - 1][j + 1], stbd[ns - 1][j]);  // forward end, +x
  }
  // Drop vertices no triangle uses (a keel corner whose triangles lay in the centreplane).
  std::vector<int> renumber(mesh.vertices.size(), -1);
  std::vector<Vertex> used;
  for (auto& t : mesh.triangles)
    for (int& v : t) {
      if (renumber[v] < 0) {
        renumber[v] = static_cast<int>(used.size());
        used.push_back(mesh.vertices[v]);
      }
      v = renumber[v];
    }
  mesh.vertices = std::move(used);
  return mesh;
}

}  // namespace seakeep::hullgen
