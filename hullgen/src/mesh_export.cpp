#include "seakeep/hullgen/mesh_export.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "seakeep/core/error.hpp"

namespace seakeep::hullgen {

namespace {
std::string line(const char* fmt, double a, double b, double c) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}
}  // namespace

std::string format_gdf(const TriangleMesh& mesh, const std::string& title, double ulen, double g) {
  std::ostringstream out;
  out << "seakeep hull mesh: " << title << " (x forward, y to port, z up; m)\n";
  out << line("%.10g %.10g", ulen, g, 0.0) << "  ULEN GRAV\n";
  out << "0 0  ISX ISY\n" << mesh.triangles.size() << "  NPAN\n";
  for (const auto& t : mesh.triangles)
    for (int k : {0, 1, 2, 2}) {
      const Vertex& p = mesh.vertices[t[k]];
      out << line("%.10g %.10g %.10g\n", p[0], p[1], p[2]);
    }
  return out.str();
}

std::string format_nemoh_dat(const TriangleMesh& mesh) {
  std::ostringstream out;
  out << "2 0\n";
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vertex& p = mesh.vertices[i];
    out << i + 1 << ' ' << line("%.10g %.10g %.10g\n", p[0], p[1], p[2]);
  }
  out << "0 0. 0. 0.\n";
  for (const auto& t : mesh.triangles) out << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << ' ' << t[2] + 1 << '\n';
  out << "0 0 0 0\n";
  return out.str();
}

std::string format_stl(const TriangleMesh& mesh, const std::string& title) {
  std::ostringstream out;
  out << "solid " << title << "\n";
  for (const auto& t : mesh.triangles) {
    const Vertex &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    double n[3] = {(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                   (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                   (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& v : n) v = len > 0.0 ? v / len : 0.0;
    out << line("facet normal %.7g %.7g %.7g\n", n[0], n[1], n[2]) << "  outer loop\n";
    for (const Vertex* p : {&a, &b, &c}) out << line("    vertex %.10g %.10g %.10g\n", (*p)[0], (*p)[1], (*p)[2]);
    out << "  endloop\nendfacet\n";
  }
  out << "endsolid " << title << "\n";
  return out.str();
}

std::string format_panel_mesh(const TriangleMesh& mesh, const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (ext == "gdf") return format_gdf(mesh, mesh.name);
  if (ext == "dat") return format_nemoh_dat(mesh);
  if (ext == "stl") return format_stl(mesh, mesh.name);
  throw core::InputError(path, "", "unsupported panel-mesh type '." + ext + "' (.gdf WAMIT, .dat Nemoh, .stl)");
}

}  // namespace seakeep::hullgen
