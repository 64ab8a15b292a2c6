// seakeep hull generate | info | sections: hull geometry and hydrostatics (hullgen/).
// Contract (issue "hullgen"): `seakeep hull info FILE --draft T --json` prints a JSON object with
// volume, displacement, waterplane_area, lcb, vcb, lcf, bmt, bml (SI; x forward from the file's
// origin, z up from the waterline) for long-CSV offsets (z up from the baseline, y half-breadth).
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "commands.hpp"
#include "hull_source.hpp"
#include "output.hpp"
#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"
#include "seakeep/hullgen/hydrostatics.hpp"
#include "seakeep/hullgen/mesh.hpp"
#include "seakeep/hullgen/mesh_export.hpp"
#include "seakeep/hullgen/offsets_io.hpp"
#include "seakeep/hullgen/parametric.hpp"
#include "seakeep/hullgen/sections.hpp"

namespace seakeep::cli {

namespace {

std::string json_value(double v) { return std::isfinite(v) ? csv_number(v) : "null"; }

hullgen::Hull read_hull(const std::string& path, const std::string& units) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (ext != "csv")
    throw core::InputError(path, "", "unsupported hull file type '." + ext + "' (long CSV x,z,y; meshes are not supported yet)");
  return hullgen::read_long_csv(path, hullgen::length_unit_scale(units));
}

// Offsets, or a mesh (STL, OBJ, OFF) sliced at `mesh.stations` stations; `mesh_out` receives the
// checked mesh when there is one.
hullgen::Hull load_hull(const std::string& path, const std::string& units, MeshSource mesh,
                        hullgen::TriangleMesh* mesh_out = nullptr) {
  if (!hullgen::is_mesh_file(path)) return read_hull(path, units);
  mesh.unit_scale = hullgen::length_unit_scale(units);
  hullgen::TriangleMesh m = read_hull_mesh(path, mesh);
  hullgen::Hull hull = mesh_hull(m, mesh);
  if (mesh_out) *mesh_out = std::move(m);
  return hull;
}

}  // namespace

void register_hull(CLI::App& app, Action& action) {
  CLI::App* hull = app.add_subcommand("hull", "Hull geometry: generate offsets, hydrostatics, sections");
  hull->require_subcommand(1);

  struct Generate {
    std::string kind, output;
    hullgen::WigleyParameters wigley;
    hullgen::BargeParameters barge;
    double length = 0, beam = 0, draft = 0, depth = 0;
    int stations = 41;
  };
  auto g = std::make_shared<Generate>();
  CLI::App* gen = hull->add_subcommand("generate", "Write the offsets (long CSV x,z,y) of a parametric hull");
  gen->add_option("kind", g->kind, "wigley or barge")->required()->check(CLI::IsMember({"wigley", "barge"}));
  gen->add_option("--length", g->length, "Length [m]");
  gen->add_option("--beam", g->beam, "Beam [m]");
  gen->add_option("--draft", g->draft, "Design draft [m] (wigley)");
  gen->add_option("--depth", g->depth, "Deck height above the baseline [m]");
  gen->add_option("--a2", g->wigley.a2, "Wigley a2 (default 0.2)");
  gen->add_option("--alpha", g->wigley.alpha, "Wigley alpha (default 0)");
  gen->add_option("--stations", g->stations, "Number of stations (default 41)");
  gen->add_option("-o,--output", g->output, "Output CSV (default: standard output); .stl, .gdf, .dat: the hull as a closed mesh");
  gen->callback([&action, g, gen] {
    action = [g, gen] {
      hullgen::Hull h;
      if (g->kind == "wigley") {
        hullgen::WigleyParameters p = g->wigley;
        if (gen->count("--length")) p.length = g->length;
        if (gen->count("--beam")) p.beam = g->beam;
        if (gen->count("--draft")) p.draft = g->draft;
        if (gen->count("--depth")) p.depth = g->depth;
        p.stations = g->stations;
        h = hullgen::wigley_hull(p);
      } else {
        for (const char* k : {"--length", "--beam", "--depth"})
          if (!gen->count(k)) throw core::InputError(k, "", "is required for a barge");
        h = hullgen::barge_hull({g->length, g->beam, g->depth, g->stations});
      }
      if (hullgen::is_mesh_file(g->output) || g->output.ends_with(".gdf") || g->output.ends_with(".dat"))
        emit(g->output, hullgen::format_panel_mesh(hullgen::hull_to_mesh(h), g->output));
      else
        emit(g->output, hullgen::format_long_csv(h));
    };
  });

  struct Info {
    std::string file, units = "m";
    double draft = 0, trim_deg = 0, kg = std::numeric_limits<double>::quiet_NaN(), rho = 1025.0;
    bool json = false;
    MeshSource mesh;
  };
  auto in = std::make_shared<Info>();
  CLI::App* info = hull->add_subcommand("info", "Hydrostatics at a draft and trim");
  info->add_option("file", in->file, "Hull offsets (long CSV x,z,y) or mesh (STL, OBJ, OFF)")->required();
  info->add_option("--up", in->mesh.up, "Mesh vertical axis: auto (refuse a Y-up look), z, y (convert a Y-up export)");
  info->add_option("--stations", in->mesh.stations, "Stations a mesh is sliced at (default 101)");
  info->add_option("--draft", in->draft, "Draft above the baseline at mid-length [m]")->required();
  info->add_option("--trim", in->trim_deg, "Trim [deg], positive bow down");
  info->add_option("--kg", in->kg, "Centre of gravity above the baseline [m] (for GM)");
  info->add_option("--rho", in->rho, "Water density [kg/m^3] (default 1025)");
  info->add_option("--units", in->units, "Length unit of the file: m, mm, cm, ft, in (default m)");
  info->add_flag("--json", in->json, "JSON instead of a table");
  info->callback([&action, in] {
    action = [in] {
      core::check::positive(in->draft, "--draft");
      core::check::in_range(in->trim_deg, -20.0, 20.0, "--trim");
      hullgen::TriangleMesh mesh;
      const hullgen::Hull h = load_hull(in->file, in->units, in->mesh, &mesh);
      const hullgen::FloatingPosition pos{in->draft, in->trim_deg * core::kPi / 180.0, 0.5 * (h.x_aft() + h.x_fore())};
      const hullgen::Hydrostatics s = hullgen::compute_hydrostatics(h, pos, in->rho, in->kg);
      std::vector<std::pair<const char*, double>> rows = {
          {"volume", s.volume}, {"displacement", s.displacement}, {"waterplane_area", s.waterplane_area},
          {"lcb", s.lcb}, {"vcb", s.vcb}, {"kb", s.kb}, {"lcf", s.lcf}, {"bmt", s.bmt}, {"bml", s.bml},
          {"gmt", s.gmt}, {"gml", s.gml}, {"draft", s.draft}, {"trim_deg", in->trim_deg},
          {"length_waterline", s.length_waterline}, {"max_beam", s.max_beam}};
      std::vector<const char*> units = {"m3", "kg", "m2", "m", "m", "m", "m", "m", "m", "m", "m", "m", "deg", "m", "m"};
      if (!mesh.triangles.empty()) {  // the check straight from the mesh (divergence theorem)
        const hullgen::MeshHydrostatics d = hullgen::mesh_hydrostatics(mesh, pos, in->rho);
        rows.insert(rows.end(), {{"direct_volume", d.volume}, {"direct_waterplane_area", d.waterplane_area},
                                 {"direct_lcb", d.lcb}, {"direct_vcb", d.vcb}, {"direct_lcf", d.lcf},
                                 {"direct_bmt", d.bmt}, {"direct_bml", d.bml}, {"wetted_area", d.wetted_area}});
        units.insert(units.end(), {"m3", "m2", "m", "m", "m", "m", "m", "m2"});
      }
      std::ostringstream out;
      if (in->json) {
        out << "{";
        bool first = true;
        for (const auto& [k, v] : rows) {
          out << (first ? "" : ", ") << '"' << k << "\": " << json_value(v);
          first = false;
        }
        out << "}\n";
      } else {
        out << "quantity,value,unit\n";
        std::size_t i = 0;
        for (const auto& [k, v] : rows) out << k << ',' << json_value(v) << ',' << units[i++] << '\n';
      }
      std::cout << out.str();
    };
  });

  struct Sections {
    std::string file, output, units = "m";
    double draft = 0, trim_deg = 0;
    int stations = 0;
    MeshSource mesh;
  };
  auto sc = std::make_shared<Sections>();
  CLI::App* sec = hull->add_subcommand("sections", "Half sections at a draft (section axes, z up from the waterline)");
  sec->add_option("file", sc->file, "Hull offsets (long CSV x,z,y) or mesh (STL, OBJ, OFF)")->required();
  sec->add_option("--up", sc->mesh.up, "Mesh vertical axis: auto, z, y (convert a Y-up export)");
  sec->add_option("--draft", sc->draft, "Draft above the baseline at mid-length [m]")->required();
  sec->add_option("--trim", sc->trim_deg, "Trim [deg], positive bow down");
  sec->add_option("--stations", sc->stations, "Resample to N stations refined towards the ends");
  sec->add_option("--units", sc->units, "Length unit of the file (default m)");
  sec->add_option("-o,--output", sc->output, "Output CSV x,y,z (default: standard output)");
  sec->callback([&action, sc] {
    action = [sc] {
      core::check::positive(sc->draft, "--draft");
      if (sc->stations > 0) sc->mesh.stations = sc->stations;  // a mesh is sliced there directly
      hullgen::Hull h = load_hull(sc->file, sc->units, sc->mesh);
      if (sc->stations > 0 && !hullgen::is_mesh_file(sc->file)) h = hullgen::resample_stations(h, sc->stations);
      const hullgen::FloatingPosition pos{sc->draft, sc->trim_deg * core::kPi / 180.0, 0.5 * (h.x_aft() + h.x_fore())};
      std::ostringstream out;
      out << "# half sections: x forward from the file's origin, y half-breadth, z up from the local waterline [m]\nx,y,z\n";
      for (const auto& s : hullgen::cut_sections(h, pos))
        for (const auto& p : s.points) out << csv_number(s.x) << ',' << csv_number(p.y) << ',' << csv_number(p.z) << '\n';
      emit(sc->output, out.str());
    };
  });

  struct MeshExport {
    std::string file, output, units = "m";
    double draft = 0;
    MeshSource mesh;
  };
  auto mx = std::make_shared<MeshExport>();
  CLI::App* msh = hull->add_subcommand("mesh", "The hull as a panel mesh: WAMIT .gdf, Nemoh .dat or STL");
  msh->add_option("file", mx->file, "Hull offsets (long CSV x,z,y) or mesh (STL, OBJ, OFF)")->required();
  msh->add_option("-o,--output", mx->output, "Output .gdf, .dat or .stl")->required();
  msh->add_option("--draft", mx->draft, "Wetted surface only, clipped at this draft, z up from the waterline [m]");
  msh->add_option("--units", mx->units, "Length unit of the file (default m)");
  msh->add_option("--up", mx->mesh.up, "Mesh vertical axis: auto, z, y (convert a Y-up export)");
  msh->callback([&action, mx, msh] {
    action = [mx, msh] {
      hullgen::format_panel_mesh({}, mx->output);  // refuses an unknown type before any work
      hullgen::TriangleMesh m;
      if (hullgen::is_mesh_file(mx->file)) {
        mx->mesh.unit_scale = hullgen::length_unit_scale(mx->units);
        m = read_hull_mesh(mx->file, mx->mesh);
      } else {
        m = hullgen::hull_to_mesh(read_hull(mx->file, mx->units));
      }
      if (msh->count("--draft")) {
        core::check::positive(mx->draft, "--draft");
        m = hullgen::wetted_surface(m, {mx->draft, 0.0, 0.0});
        for (auto& v : m.vertices) v[2] -= mx->draft;
      }
      emit(mx->output, hullgen::format_panel_mesh(m, mx->output));
    };
  });
}

}  // namespace seakeep::cli
