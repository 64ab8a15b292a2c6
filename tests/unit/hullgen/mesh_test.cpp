// Hull meshes (hullgen/mesh.hpp): the Wigley written as STL and sliced back matches its formula
// within the mesh's chord error; hydrostatics from the mesh (sliced, and directly by the
// divergence theorem) agree with the offsets within 0.1 %; the rectangular barge is exact; open,
// flipped, inconsistent, Y-up, asymmetric and multi-loop meshes and malformed files are detected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/hullgen/hydrostatics.hpp"
#include "seakeep/hullgen/mesh.hpp"
#include "seakeep/hullgen/mesh_export.hpp"
#include "seakeep/hullgen/parametric.hpp"

using namespace seakeep;
using namespace seakeep::hullgen;

namespace {

std::filesystem::path scratch() {
  static const auto dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("seakeep_mesh_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

std::string write(const std::string& name, const std::string& content) {
  const auto path = (scratch() / name).string();
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// Binary STL (80-byte header, uint32 count, per facet normal + 3 vertices as float32, uint16).
std::string binary_stl(const TriangleMesh& m) {
  std::string out(80, ' ');
  auto put = [&](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
  const std::uint32_t n = static_cast<std::uint32_t>(m.triangles.size());
  put(&n, 4);
  for (const auto& t : m.triangles) {
    const float zero[3] = {0.f, 0.f, 0.f};
    put(zero, 12);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) {
        const float v = static_cast<float>(m.vertices[t[k]][c]);
        put(&v, 4);
      }
    const std::uint16_t attr = 0;
    put(&attr, 2);
  }
  return out;
}

WigleyParameters wigley(double alpha, int stations, int points) {
  WigleyParameters p;  // Journee's Wigley III (alpha = 0) or I (alpha = 1): L 3, B 0.3, T 0.1875
  p.alpha = alpha;
  p.stations = stations;
  p.points = points;
  return p;
}

TriangleMesh checked(TriangleMesh m, MeshReport* r = nullptr, UpAxis up = UpAxis::automatic) {
  MeshReport local;
  check_mesh(m, up, r ? *r : local);
  return m;
}

}  // namespace

TEST(HullMesh, LoftedWigleyIsClosedAndOutward) {
  MeshReport r;
  const TriangleMesh m = checked(hull_to_mesh(wigley_hull(wigley(0.0, 41, 21))), &r);
  EXPECT_EQ(r.border_edges, 0u);
  EXPECT_FALSE(r.flipped);
  EXPECT_FALSE(r.open_top);
  // Euler characteristic of a closed surface of genus 0: V - E + F = 2 with E = 3F/2.
  EXPECT_EQ(static_cast<long>(m.vertices.size()) - static_cast<long>(m.triangles.size()) / 2, 2);
}

TEST(HullMesh, StlRoundTripMatchesTheFormulaWithinTheChordError) {
  for (double alpha : {0.0, 1.0}) {
    const WigleyParameters p = wigley(alpha, 61, 24);
    const TriangleMesh lofted = hull_to_mesh(wigley_hull(p));
    for (const bool binary : {false, true}) {
      const std::string file = write(binary ? "wigley_bin.stl" : "wigley.stl",
                                     binary ? binary_stl(lofted) : format_stl(lofted, "wigley"));
      MeshReport report;
      const TriangleMesh mesh = read_mesh(file, {}, &report);
      ASSERT_EQ(mesh.triangles.size(), lofted.triangles.size());
      EXPECT_EQ(report.border_edges, 0u);
      // Stations halfway between the mesh's, where the cut crosses the triangles' interiors.
      MeshSliceOptions opt;
      const double dx = p.length / (p.stations - 1);
      for (int i = 0; i + 1 < p.stations; i += 3) opt.x.push_back(-0.5 * p.length + (i + 0.5) * dx);
      const Hull hull = slice_mesh(mesh, opt);
      // Chord error of linear interpolation on a triangle of the (x, z) grid (Taylor remainder):
      // |e| <= (dx^2 |y_xx| + 2 dx dz |y_xz| + dz^2 |y_zz|) / 2, maxima of the formula's second
      // derivatives by central differences; dz the largest point spacing (cosine spacing).
      double dz = 0.0;  // largest step of the cosine-spaced points z_j = T (1 - cos(pi j / n)) / 2
      for (int j = 0; j < p.points; ++j)
        dz = std::max(dz, 0.5 * p.draft * (std::cos(core::kPi * j / p.points) - std::cos(core::kPi * (j + 1) / p.points)));
      double mxx = 0, mxz = 0, mzz = 0;
      const double h = 1e-4;
      for (int a = 1; a < 200; ++a)
        for (int b = 1; b < 200; ++b) {
          const double x = -0.5 * p.length + p.length * a / 200.0, z = p.draft * b / 200.0;
          auto y = [&](double u, double v) { return p.half_breadth(u, v); };
          mxx = std::max(mxx, std::abs(y(x + h, z) - 2 * y(x, z) + y(x - h, z)) / (h * h));
          mzz = std::max(mzz, std::abs(y(x, z + h) - 2 * y(x, z) + y(x, z - h)) / (h * h));
          mxz = std::max(mxz, std::abs(y(x + h, z + h) - y(x + h, z - h) - y(x - h, z + h) + y(x - h, z - h)) / (4 * h * h));
        }
      // 10 % margin for maxima that fall between the 200 x 200 sampling points.
      const double chord = 1.1 * 0.5 * (dx * dx * mxx + 2 * dx * dz * mxz + dz * dz * mzz);
      const double float_rounding = binary ? 1e-7 * p.length : 1e-9;
      double worst = 0.0;
      for (const Station& s : hull.stations)
        for (const OffsetPoint& q : s.points)
          if (q.z <= p.draft) worst = std::max(worst, std::abs(q.y - p.half_breadth(s.x, q.z)));
      EXPECT_LE(worst, chord + float_rounding) << "alpha " << alpha << " binary " << binary;
      // Tighter, exact to the file's rounding (10 digits ASCII, float32 binary): each cut point
      // lies on the mesh's own triangle, the linear interpolant of the node offsets (the quad
      // (i,j) (i,j+1) (i+1,j+1) (i+1,j) split along (i,j)-(i+1,j+1)).
      auto node_y = [&](int i, int j) { return j == 0 ? 0.0 : p.half_breadth(-0.5 * p.length + i * dx, 0.5 * p.draft * (1.0 - std::cos(core::kPi * j / p.points))); };
      double off_plane = 0.0;
      for (const Station& s : hull.stations) {
        const int i = static_cast<int>(std::floor((s.x + 0.5 * p.length) / dx));
        const double u = (s.x + 0.5 * p.length) / dx - i;
        for (const OffsetPoint& q : s.points) {
          if (q.z >= p.draft) continue;
          const double c = 1.0 - 2.0 * q.z / p.draft;  // z = T (1 - cos(pi j / n)) / 2
          int j = std::min(p.points - 1, static_cast<int>(std::floor(std::acos(std::clamp(c, -1.0, 1.0)) * p.points / core::kPi)));
          const double z0 = 0.5 * p.draft * (1.0 - std::cos(core::kPi * j / p.points));
          const double z1 = 0.5 * p.draft * (1.0 - std::cos(core::kPi * (j + 1) / p.points));
          const double v = (q.z - z0) / (z1 - z0);
          const double ya = node_y(i, j), yb = node_y(i, j + 1), yc = node_y(i + 1, j + 1), yd = node_y(i + 1, j);
          const double y = v >= u ? ya + (yc - yb) * u + (yb - ya) * v : ya + (yd - ya) * u + (yc - yd) * v;
          off_plane = std::max(off_plane, std::abs(q.y - y));
        }
      }
      EXPECT_LE(off_plane, binary ? 1e-7 : 1e-9) << "alpha " << alpha << " binary " << binary;
      EXPECT_GT(worst, 0.01 * chord);  // the bound is not vacuous: the mesh does deviate
      // Every station runs keel (centreline, z = 0) to deck.
      for (const Station& s : hull.stations) {
        EXPECT_NEAR(s.points.front().y, 0.0, 1e-12);
        EXPECT_NEAR(s.points.front().z, 0.0, 1e-6);
        EXPECT_NEAR(s.points.back().z, 1.5 * p.draft, 1e-6);
      }
    }
  }
}

TEST(HullMesh, HydrostaticsFromMeshAndOffsetsAgreeWithin0p1Percent) {
  const WigleyParameters p = wigley(0.0, 81, 32);
  const Hull offsets = wigley_hull(p);
  const TriangleMesh mesh = read_mesh(write("w.stl", format_stl(hull_to_mesh(offsets), "w")), {});
  MeshSliceOptions opt;
  opt.stations = 101;
  const Hull sliced = slice_mesh(mesh, opt);
  for (const double trim_deg : {0.0, 0.5}) {
    const FloatingPosition pos{p.draft, trim_deg * core::kPi / 180.0, 0.0};
    const Hydrostatics ref = compute_hydrostatics(offsets, pos, 1025.0, 0.0);
    const Hydrostatics fromslices = compute_hydrostatics(sliced, pos, 1025.0, 0.0);
    const MeshHydrostatics direct = mesh_hydrostatics(mesh, pos, 1025.0);
    auto agree = [&](double a, double b, double scale, const char* what) {
      EXPECT_LE(std::abs(a - b), 1e-3 * scale) << what << " trim " << trim_deg << ": " << a << " vs " << b;
    };
    for (const auto& [v, name] : {std::pair{fromslices.volume, "sliced"}, std::pair{direct.volume, "direct"}})
      agree(v, ref.volume, ref.volume, name);
    agree(fromslices.waterplane_area, ref.waterplane_area, ref.waterplane_area, "awp sliced");
    agree(direct.waterplane_area, ref.waterplane_area, ref.waterplane_area, "awp direct");
    agree(direct.lcb, ref.lcb, p.length, "lcb direct");  // zero at even keel: relative to L
    agree(fromslices.lcb, ref.lcb, p.length, "lcb sliced");
    agree(direct.lcf, ref.lcf, p.length, "lcf direct");
    agree(direct.kb, ref.kb, ref.kb, "kb direct");
    agree(fromslices.kb, ref.kb, ref.kb, "kb sliced");
    agree(direct.bmt, ref.bmt, ref.bmt, "bmt direct");
    agree(fromslices.bmt, ref.bmt, ref.bmt, "bmt sliced");
    agree(direct.bml, ref.bml, ref.bml, "bml direct");
    agree(fromslices.bml, ref.bml, ref.bml, "bml sliced");
    agree(direct.vcb, ref.vcb, ref.kb, "vcb direct");
  }
  // And against the closed form (hydrostatics_test): V = (B L T / 2)(2/3)(4/3 + 4 a2 / 15).
  const double v = 0.5 * p.beam * p.length * p.draft * (2.0 / 3.0) * (4.0 / 3.0 + 4.0 * p.a2 / 15.0);
  EXPECT_NEAR(mesh_hydrostatics(mesh, {p.draft, 0.0, 0.0}, 1025.0).volume, v, 1e-3 * v);
}

TEST(HullMesh, BargeIsExact) {
  // Polyhedral geometry is represented exactly: V = L B T, KB = T/2, Awp = L B, BMt = B^2/(12 T),
  // BMl = L^2/(12 T) (box formulae), by both routes.
  const double L = 10.0, B = 4.0, D = 2.0, T = 1.25;
  const TriangleMesh mesh = checked(hull_to_mesh(barge_hull({L, B, D, 5})));
  const MeshHydrostatics h = mesh_hydrostatics(mesh, {T, 0.0, 0.0}, 1000.0);
  EXPECT_NEAR(h.volume, L * B * T, 1e-12 * L * B * T);
  EXPECT_NEAR(h.kb, 0.5 * T, 1e-12);
  EXPECT_NEAR(h.waterplane_area, L * B, 1e-12 * L * B);
  EXPECT_NEAR(h.bmt, B * B / (12 * T), 1e-12);
  EXPECT_NEAR(h.bml, L * L / (12 * T), 1e-10);
  EXPECT_NEAR(h.wetted_area, L * B + 2 * T * (L + B), 1e-10);
  MeshSliceOptions opt;
  opt.stations = 11;
  const Hydrostatics s = compute_hydrostatics(slice_mesh(mesh, opt), {T, 0.0, 0.0}, 1000.0, 0.0);
  // The end stations sit 1e-6 L inside the transoms.
  EXPECT_NEAR(s.volume, L * B * T * (1 - 2e-6), 1e-9 * L * B * T);
  EXPECT_NEAR(s.bmt, B * B / (12 * T), 1e-9);
}

TEST(HullMesh, FlippedNormalsAreReversedWithANote) {
  TriangleMesh m = hull_to_mesh(barge_hull({10.0, 4.0, 2.0, 3}));
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  MeshReport r;
  m = checked(m, &r);
  EXPECT_TRUE(r.flipped);
  EXPECT_NEAR(enclosed_volume(m, 2.0), 80.0, 1e-9);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("reversed"), std::string::npos);
}

TEST(HullMesh, InconsistentOpenAsymmetricMeshesAreRefused) {
  const TriangleMesh good = hull_to_mesh(wigley_hull(wigley(0.0, 21, 10)));
  auto refused = [](TriangleMesh m, const std::string& words) {
    try {
      checked(std::move(m));
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted, expected: " << words;
  };
  TriangleMesh one_flipped = good;
  std::swap(one_flipped.triangles[7][1], one_flipped.triangles[7][2]);
  refused(one_flipped, "inconsistent normals");
  TriangleMesh holed = good;
  holed.triangles.erase(holed.triangles.begin() + 40);
  refused(holed, "open mesh: 3 border edges");
  TriangleMesh shifted = good;
  for (Vertex& v : shifted.vertices) v[1] += 0.05;
  refused(shifted, "not symmetric about the centreplane");
  TriangleMesh doubled = good;
  doubled.triangles.push_back(good.triangles[3]);
  refused(doubled, "non-manifold");
}

TEST(HullMesh, WettedSurfaceMeshOpenAtTheWaterlineIsAccepted) {
  const WigleyParameters p = wigley(0.0, 41, 20);
  const TriangleMesh closed = checked(hull_to_mesh(wigley_hull(p)));
  const FloatingPosition pos{p.draft, 0.0, 0.0};
  MeshReport r;
  const TriangleMesh wet = checked(wetted_surface(closed, pos), &r);
  EXPECT_TRUE(r.open_top);
  EXPECT_NEAR(r.open_top_z, p.draft, 1e-12);
  // The immersed body is the same: identical divergence-theorem integrals.
  const MeshHydrostatics a = mesh_hydrostatics(closed, pos, 1025.0), b = mesh_hydrostatics(wet, pos, 1025.0);
  EXPECT_NEAR(b.volume, a.volume, 1e-12 * a.volume);
  EXPECT_NEAR(b.waterplane_area, a.waterplane_area, 1e-12 * a.waterplane_area);
  EXPECT_NEAR(b.bml, a.bml, 1e-10 * a.bml);
  // Sliced, its stations end at the waterline (the open top).
  MeshSliceOptions opt;
  opt.stations = 41;
  const Hydrostatics s = compute_hydrostatics(slice_mesh(wet, opt), pos, 1025.0, 0.0);
  EXPECT_NEAR(s.volume, a.volume, 1e-3 * a.volume);
}

TEST(HullMesh, YUpExportIsDetectedAndConverted) {
  const TriangleMesh zup = hull_to_mesh(wigley_hull(wigley(0.0, 21, 10)));
  TriangleMesh yup = zup;
  for (Vertex& v : yup.vertices) v = {v[0], v[2], -v[1]};  // a Z-up model exported Y-up
  const std::string file = write("yup.off", [&] {
    std::ostringstream o;
    o << "OFF\n" << yup.vertices.size() << ' ' << yup.triangles.size() << " 0\n";
    for (const Vertex& v : yup.vertices) o << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
    for (const auto& t : yup.triangles) o << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    return o.str();
  }());
  try {
    read_mesh(file, {});
    ADD_FAILURE() << "Y-up mesh accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("looks Y-up"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--up y"), std::string::npos) << e.what();
    EXPECT_EQ(e.where(), file);
  }
  MeshReport r;
  const TriangleMesh converted = read_mesh(file, {1.0, UpAxis::y}, &r);
  EXPECT_TRUE(r.converted_y_up);
  const FloatingPosition pos{0.1875, 0.0, 0.0};
  EXPECT_NEAR(mesh_hydrostatics(converted, pos, 1025.0).volume, mesh_hydrostatics(checked(zup), pos, 1025.0).volume, 1e-5);
}

TEST(HullMesh, SeveralLoopsAtAStation) {
  const TriangleMesh mono = hull_to_mesh(wigley_hull(wigley(0.0, 21, 10)));
  // Catamaran: two demihulls 1 m apart, no loop crosses the centreplane: refused.
  TriangleMesh cat;
  for (const double offset : {-0.5, 0.5}) {
    const int base = static_cast<int>(cat.vertices.size());
    for (Vertex v : mono.vertices) cat.vertices.push_back({v[0], v[1] + offset, v[2]});
    for (auto t : mono.triangles) cat.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  cat.name = "cat";
  cat = checked(cat);
  try {
    slice_mesh(cat, {});
    ADD_FAILURE() << "catamaran sliced";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("multihull"), std::string::npos) << e.what();
  }
  // Monohull with two separate bilge-keel boxes beside it: kept hull, appendages dropped, noted;
  // the hull's sections are unchanged.
  TriangleMesh app = mono;
  for (const double side : {-1.0, 1.0}) {
    const TriangleMesh box = hull_to_mesh(barge_hull({1.0, 0.05, 0.05, 2}));
    const int base = static_cast<int>(app.vertices.size());
    for (Vertex v : box.vertices) app.vertices.push_back({v[0], v[1] + side * 0.225, v[2] + 0.05});
    for (auto t : box.triangles) app.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  app = checked(app);
  MeshSliceOptions opt;
  opt.x = {-0.25, 0.0, 0.25, 1.0};
  std::vector<std::string> notes;
  const Hull with = slice_mesh(app, opt, &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("6 loops beside the hull"), std::string::npos) << notes[0];
  const Hull without = slice_mesh(checked(mono), opt);
  for (std::size_t i = 0; i < opt.x.size(); ++i) EXPECT_EQ(with.stations[i].points.size(), without.stations[i].points.size());
}

TEST(HullMesh, MalformedFilesAreRefusedNamingTheFile) {
  const TriangleMesh m = hull_to_mesh(barge_hull({10.0, 4.0, 2.0, 3}));
  std::string truncated = binary_stl(m);
  truncated.resize(truncated.size() - 30);
  const std::pair<const char*, std::string> cases[] = {
      {"empty.stl", ""},
      {"words.stl", "solid x\n facet normal 0 0 1\n outer loop\n vertex 1 2\n endloop\nendfacet\nendsolid\n"},
      {"truncated.stl", truncated},
      {"index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"},
      {"nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n"},
      {"line.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"},
      {"flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
  };
  for (const auto& [name, content] : cases) {
    const std::string file = write(name, content);
    try {
      read_mesh(file, {});
      ADD_FAILURE() << name << " accepted";
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.where().rfind(file, 0), 0u) << name << ": " << e.what();  // the file, with its line for OFF
    }
  }
  EXPECT_THROW(read_mesh((scratch() / "hull.ply").string(), {}), core::InputError);
  // OFF is checked line by line: the bad index is named with its line.
  try {
    read_mesh(write("index2.off", "OFF\n# comment\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), {});
    ADD_FAILURE();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), (scratch() / "index2.off").string() + ":7");
    EXPECT_EQ(e.field(), "face");
  }
}

TEST(HullMesh, ExportsCarryTheWettedBody) {
  // The exported panels, read back as numbers, enclose the immersed volume with outward normals:
  // V = sum over panels of z_centroid * projected area (divergence theorem, lid at z = 0).
  const WigleyParameters p = wigley(0.0, 41, 20);
  const TriangleMesh closed = checked(hull_to_mesh(wigley_hull(p)));
  const FloatingPosition pos{p.draft, 0.0, 0.0};
  TriangleMesh wet = wetted_surface(closed, pos);
  for (Vertex& v : wet.vertices) v[2] -= p.draft;  // z up from the waterline, as panel codes want
  const double v_ref = mesh_hydrostatics(closed, pos, 1025.0).volume;
  std::istringstream gdf(format_gdf(wet, "wigley"));
  std::string header;
  std::getline(gdf, header);
  double ulen, grav, v = 0.0;
  int isx, isy, npan;
  gdf >> ulen >> grav;
  gdf.ignore(1000, '\n');
  gdf >> isx >> isy;
  gdf.ignore(1000, '\n');
  gdf >> npan;
  gdf.ignore(1000, '\n');
  ASSERT_EQ(npan, static_cast<int>(wet.triangles.size()));
  EXPECT_EQ(ulen, 1.0);
  EXPECT_EQ(grav, 9.80665);
  for (int i = 0; i < npan; ++i) {
    double q[4][3];
    for (auto& c : q) gdf >> c[0] >> c[1] >> c[2];
    // quad area vector z-component (1/2)(d1 x d2)_z with diagonals d1 = q2 - q0, d2 = q3 - q1
    const double az = 0.5 * ((q[2][0] - q[0][0]) * (q[3][1] - q[1][1]) - (q[2][1] - q[0][1]) * (q[3][0] - q[1][0]));
    v += az * (q[0][2] + q[1][2] + q[2][2]) / 3.0;  // triangles: q[3] repeats q[2]
  }
  EXPECT_NEAR(v, v_ref, 1e-8 * v_ref);
  std::istringstream dat(format_nemoh_dat(wet));
  int two, sym;
  dat >> two >> sym;
  EXPECT_EQ(two, 2);
  EXPECT_EQ(sym, 0);
  long nodes = 0, id = 0;
  double x, y, z;
  while (dat >> id >> x >> y >> z && id != 0) ++nodes;
  EXPECT_EQ(nodes, static_cast<long>(wet.vertices.size()));
}
