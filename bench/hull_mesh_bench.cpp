// Slicing and hydrostatics of a 100k-triangle hull mesh (issue 3 acceptance): a Wigley III
// lofted through 251 stations of 100 points (100 400 triangles), sliced at 101 stations with
// CGAL::Polygon_mesh_slicer (the AABB tree built per call, as `hull info` does) and integrated;
// and the direct divergence-theorem hydrostatics of the same mesh.
#include <benchmark/benchmark.h>

#include <sstream>

#include "seakeep/hullgen/hydrostatics.hpp"
#include "seakeep/hullgen/mesh.hpp"
#include "seakeep/hullgen/mesh_export.hpp"
#include "seakeep/hullgen/parametric.hpp"

namespace {

using namespace seakeep::hullgen;

const TriangleMesh& wigley_mesh() {
  static const TriangleMesh mesh = [] {
    WigleyParameters p;
    p.stations = 251;
    p.points = 99;
    TriangleMesh m = hull_to_mesh(wigley_hull(p));
    MeshReport r;
    check_mesh(m, UpAxis::z, r);
    return m;
  }();
  return mesh;
}

void BM_SliceAndHydrostatics(benchmark::State& state) {
  const TriangleMesh& mesh = wigley_mesh();
  MeshSliceOptions opt;
  opt.stations = 101;
  for (auto _ : state) {
    const Hull hull = slice_mesh(mesh, opt);
    benchmark::DoNotOptimize(compute_hydrostatics(hull, {0.1875, 0.0, 0.0}, 1025.0, 0.1).volume);
  }
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK(BM_SliceAndHydrostatics)->Unit(benchmark::kMillisecond);

void BM_DirectMeshHydrostatics(benchmark::State& state) {
  const TriangleMesh& mesh = wigley_mesh();
  for (auto _ : state) benchmark::DoNotOptimize(mesh_hydrostatics(mesh, {0.1875, 0.0, 0.0}, 1025.0).volume);
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK(BM_DirectMeshHydrostatics)->Unit(benchmark::kMillisecond);

void BM_ReadAsciiStl(benchmark::State& state) {
  const std::string text = format_stl(wigley_mesh(), "wigley");
  for (auto _ : state) {
    std::istringstream in(text);
    benchmark::DoNotOptimize(parse_mesh(in, MeshFormat::stl, "bench.stl", {}).triangles.size());
  }
}
BENCHMARK(BM_ReadAsciiStl)->Unit(benchmark::kMillisecond);

}  // namespace
