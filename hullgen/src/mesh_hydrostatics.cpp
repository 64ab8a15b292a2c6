// Hydrostatics straight from a closed (or top-open) mesh, a check on the sliced stations. Each
// triangle is clipped at the waterplane s = z - w(x) = 0, w(x) = T + (x - x_ref) tan(trim); by the
// divergence theorem over the immersed body closed by its waterplane lid, with outward normals n:
//   V = int s n_z dA,  int x dV = int x s n_z dA,  int z dV = int (z^2 - w^2)/2 n_z dA
// (each field vanishes on the lid), and for any g(x, y) int_lid g dA = -int_wet g n_z dA
// (div (0, 0, g) = 0) gives the waterplane area and its moments as horizontal projections.
// Integrands are at most quadratic: the edge-midpoint rule is exact on each triangle.
#include <cmath>
#include <map>

#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"
#include "seakeep/hullgen/mesh.hpp"

namespace seakeep::hullgen {

namespace {

// Calls f(a, b, c) for the triangles of the part of triangle t below s = 0.
template <class F>
void clipped_triangles(const TriangleMesh& mesh, const std::array<int, 3>& t, const FloatingPosition& pos, F&& f) {
  Vertex poly[4];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const Vertex& a = mesh.vertices[t[k]];
    const Vertex& b = mesh.vertices[t[(k + 1) % 3]];
    const double sa = a[2] - pos.waterline_z(a[0]), sb = b[2] - pos.waterline_z(b[0]);
    if (sa <= 0.0) poly[n++] = a;
    if ((sa < 0.0 && sb > 0.0) || (sa > 0.0 && sb < 0.0)) {
      // From the lower-indexed end, so both triangles of an edge get the same point bit for bit.
      const bool forward = t[k] < t[(k + 1) % 3];
      const Vertex &p = forward ? a : b, &q = forward ? b : a;
      const double sp = forward ? sa : sb, sq = forward ? sb : sa;
      const double u = sp / (sp - sq);
      poly[n++] = {p[0] + u * (q[0] - p[0]), p[1] + u * (q[1] - p[1]), p[2] + u * (q[2] - p[2])};
    }
  }
  for (int k = 1; k + 1 < n; ++k) f(poly[0], poly[k], poly[k + 1]);
}

}  // namespace

MeshHydrostatics mesh_hydrostatics(const TriangleMesh& mesh, const FloatingPosition& position, double rho) {
  position.validate();
  core::check::positive(rho, "rho");
  double v = 0, mx = 0, mz = 0, awp = 0, ax = 0, ax2 = 0, ay2 = 0, wet = 0;
  for (const auto& t : mesh.triangles)
    clipped_triangles(mesh, t, position, [&](const Vertex& a, const Vertex& b, const Vertex& c) {
      const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const double nx = e1[1] * e2[2] - e1[2] * e2[1], ny = e1[2] * e2[0] - e1[0] * e2[2];
      const double az = 0.5 * (e1[0] * e2[1] - e1[1] * e2[0]);  // n_z dA
      wet += 0.5 * std::sqrt(nx * nx + ny * ny + 4.0 * az * az);
      const Vertex* corner[3] = {&a, &b, &c};
      for (int k = 0; k < 3; ++k) {  // edge midpoints, weight az / 3 each
        const Vertex& p = *corner[k];
        const Vertex& q = *corner[(k + 1) % 3];
        const double x = 0.5 * (p[0] + q[0]), y = 0.5 * (p[1] + q[1]), z = 0.5 * (p[2] + q[2]);
        const double w = position.waterline_z(x), s = z - w, wgt = az / 3.0;
        v += wgt * s;
        mx += wgt * x * s;
        mz += wgt * 0.5 * (z * z - w * w);
        awp -= wgt;
        ax -= wgt * x;
        ax2 -= wgt * x * x;
        ay2 -= wgt * y * y;
      }
    });
  if (!(v > 0.0)) throw core::InputError(mesh.name, "draft", "value " + core::check::number(position.draft) + ": no immersed volume");
  MeshHydrostatics h;
  h.volume = v;
  h.displacement = rho * v;
  h.lcb = mx / v;
  h.kb = mz / v;
  h.vcb = h.kb - position.waterline_z(position.x_ref);
  h.waterplane_area = awp;
  h.lcf = awp > 0.0 ? ax / awp : 0.0;
  h.it = ay2;
  h.il = ax2 - h.lcf * h.lcf * awp;
  h.bmt = h.it / v;
  h.bml = h.il / v;
  h.wetted_area = wet;
  return h;
}

TriangleMesh wetted_surface(const TriangleMesh& mesh, const FloatingPosition& position) {
  position.validate();
  TriangleMesh out;
  out.name = mesh.name;
  std::map<Vertex, int> index;  // welds the clipped points shared by neighbouring triangles
  auto vertex = [&](const Vertex& p) {
    const auto [it, fresh] = index.emplace(p, static_cast<int>(out.vertices.size()));
    if (fresh) out.vertices.push_back(p);
    return it->second;
  };
  for (const auto& t : mesh.triangles)
    clipped_triangles(mesh, t, position, [&](const Vertex& a, const Vertex& b, const Vertex& c) {
      const std::array<int, 3> tri{vertex(a), vertex(b), vertex(c)};
      if (tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]) out.triangles.push_back(tri);
    });
  if (out.triangles.empty())
    throw core::InputError(mesh.name, "draft", "value " + core::check::number(position.draft) + ": the hull is out of the water");
  return out;
}

}  // namespace seakeep::hullgen
