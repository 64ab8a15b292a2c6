// seakeep hull generate | info | sections: hull geometry and hydrostatics (hullgen/).
// Contract (issue "hullgen"): `seakeep hull info FILE --draft T --json` prints a JSON object with
// volume, displacement, waterplane_area, lcb, vcb, lcf, bmt, bml (SI; x forward from the file's
// origin, z up from the waterline) for long-CSV offsets (z up from the baseline, y half-breadth).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "commands.hpp"
#include "hull_input.hpp"
#include "seakeep/hullgen/lewis_hull.hpp"
#include "output.hpp"
#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/text_file.hpp"
#include "seakeep/core/validate.hpp"
#include "seakeep/hullgen/demihull_pair.hpp"
#include "seakeep/hullgen/hydrostatics.hpp"
#include "seakeep/hullgen/mesh.hpp"
#include "seakeep/hullgen/mesh_export.hpp"
#include "seakeep/hullgen/offsets_file.hpp"
#include "seakeep/hullgen/offsets_io.hpp"
#include "seakeep/hullgen/parametric.hpp"
#include "seakeep/hullgen/sections.hpp"

namespace seakeep::cli {

namespace {

std::string json_value(double v) { return std::isfinite(v) ? csv_number(v) : "null"; }

// The hull library blames a draft that misses the hull on the hull file (its `draft` field); on
// the command line the draft came from --draft, so the option is named and the file added.
template <class F>
auto naming_the_draft_option(const hullgen::Hull& h, F f) {
  try {
    return f();
  } catch (const core::InputError& e) {
    if (e.field() != "draft" || e.where() != h.name) throw;
    std::string message = e.what();
    const std::string prefix = e.where() + ": field 'draft': ";
    if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
    throw core::InputError("--draft", "", message + " (hull " + h.name + ")");
  }
}

}  // namespace

void register_hull(CLI::App& app, Action& action) {
  CLI::App* hull = app.add_subcommand("hull", "Hull geometry: generate offsets, hydrostatics, sections");
  hull->require_subcommand(1);

  struct Generate {
    std::string kind, output;
    hullgen::WigleyParameters wigley;
    hullgen::BargeParameters barge;
    double length = 0, beam = 0, draft = 0, depth = 0, separation = 0;
    int stations = 41, points = 41;
    std::string curves;
  };
  auto g = std::make_shared<Generate>();
  CLI::App* gen = hull->add_subcommand("generate", "Write the offsets of a parametric hull (.csv long CSV, .offsets native)");
  gen->add_option("kind", g->kind, "wigley, barge, lewis or catamaran")
      ->required()
      ->check(CLI::IsMember({"wigley", "barge", "lewis", "catamaran"}));
  gen->add_option("--length", g->length, "Length [m]");
  gen->add_option("--beam", g->beam, "Beam [m]");
  gen->add_option("--draft", g->draft, "Design draft [m] (wigley)");
  gen->add_option("--depth", g->depth, "Deck height above the baseline [m]");
  gen->add_option("--a2", g->wigley.a2, "Wigley a2 (default 0.2)");
  gen->add_option("--alpha", g->wigley.alpha, "Wigley alpha (default 0)");
  gen->add_option("--stations", g->stations, "Number of stations (default 41)")->check(CLI::Range(0, hullgen::kMaxGeneratedStations));
  gen->add_option("--separation", g->separation, "Between the demihulls' centreplanes [m] (catamaran)");
  gen->add_option("--curves", g->curves, "CSV x,area,beam,draft: sectional area, beam and draft curves (lewis)");
  gen->add_option("--points", g->points, "Points per Lewis section, keel to waterline (default 41)")->check(CLI::Range(0, hullgen::kMaxGeneratedStations));
  gen->add_option("-o,--output", g->output,
                  "Output .csv or .offsets (default: standard output; a catamaran is native); .stl, .gdf, .dat: the hull as a closed mesh");
  gen->callback([&action, g, gen] {
    action = [g, gen] {
      hullgen::Hull h;
      if (g->kind == "wigley" || g->kind == "catamaran") {
        hullgen::WigleyParameters p = g->wigley;
        if (gen->count("--length")) p.length = g->length;
        if (gen->count("--beam")) p.beam = g->beam;
        if (gen->count("--draft")) p.draft = g->draft;
        if (gen->count("--depth")) p.depth = g->depth;
        p.stations = g->stations;
        if (g->kind == "wigley") {
          h = hullgen::wigley_hull(p);
        } else {
          if (!gen->count("--separation")) throw core::InputError("--separation", "", "is required for a catamaran");
          h = hullgen::wigley_catamaran({p, g->separation});
        }
      } else if (g->kind == "lewis") {
        if (g->curves.empty()) throw core::InputError("--curves", "", "is required for a Lewis hull (CSV x,area,beam,draft)");
        seakeep::core::check_input_file(g->curves);
        std::ifstream in(g->curves);
        if (!in) throw core::InputError(g->curves, "", "cannot open file for reading");
        hullgen::LewisHullParameters p;
        p.stations = hullgen::parse_lewis_curves(in, g->curves);
        p.source = g->curves;
        p.depth = gen->count("--depth") ? g->depth : 0.0;
        p.points = g->points;
        h = hullgen::lewis_hull(p);
      } else {
        for (const char* k : {"--length", "--beam", "--depth"})
          if (!gen->count(k)) throw core::InputError(k, "", "is required for a barge");
        h = hullgen::barge_hull({g->length, g->beam, g->depth, g->stations});
      }
      if (hullgen::is_mesh_file(g->output) || g->output.ends_with(".gdf") || g->output.ends_with(".dat"))
        emit(g->output, hullgen::format_panel_mesh(hullgen::hull_to_mesh(h), g->output));
      else
        emit(g->output, hullgen::format_offsets_for(g->output, h));
    };
  });

  struct Info {
    HullInput input;
    double draft = 0, trim_deg = 0, kg = std::numeric_limits<double>::quiet_NaN(), rho = core::kRhoSeaWater;
    bool json = false;
  };
  auto in = std::make_shared<Info>();
  CLI::App* info = hull->add_subcommand("info", "Hydrostatics at a draft and trim");
  in->input.add_options(info);
  info->add_option("--stations", in->input.mesh_stations, "Stations a mesh is sliced at (default 101)")->check(CLI::Range(0, hullgen::kMaxGeneratedStations));
  info->add_option("--draft", in->draft, "Draft above the baseline at mid-length [m]")->required();
  info->add_option("--trim", in->trim_deg, "Trim [deg], positive bow down");
  info->add_option("--kg", in->kg, "Centre of gravity above the baseline [m] (for GM)");
  info->add_option("--rho", in->rho, "Water density [kg/m^3] (default 1025)");
  info->add_flag("--json", in->json, "JSON instead of a table");
  info->callback([&action, in] {
    action = [in] {
      core::check::positive(in->draft, "--draft");
      core::check::in_range(in->trim_deg, -20.0, 20.0, "--trim");
      hullgen::TriangleMesh mesh;
      const hullgen::Hull h = in->input.read(&mesh);
      const hullgen::FloatingPosition pos{in->draft, in->trim_deg * core::kPi / 180.0, 0.5 * (h.x_aft() + h.x_fore())};
      const hullgen::Hydrostatics s =
          naming_the_draft_option(h, [&] { return hullgen::compute_hydrostatics(h, pos, in->rho, in->kg); });
      std::vector<std::pair<const char*, double>> rows = {
          {"volume", s.volume}, {"displacement", s.displacement}, {"waterplane_area", s.waterplane_area},
          {"lcb", s.lcb}, {"vcb", s.vcb}, {"kb", s.kb}, {"lcf", s.lcf}, {"bmt", s.bmt}, {"bml", s.bml},
          {"gmt", s.gmt}, {"gml", s.gml}, {"draft", s.draft}, {"trim_deg", in->trim_deg},
          {"length_waterline", s.length_waterline}, {"max_beam", s.max_beam},
          {"demihull_separation", h.demihull_separation}};
      std::vector<const char*> units = {"m3", "kg", "m2", "m", "m", "m", "m", "m", "m", "m", "m", "m", "deg", "m", "m", "m"};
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

  register_hull_fair(*hull, action);

  struct Sections {
    HullInput input;
    std::string output;
    double draft = 0, trim_deg = 0;
    int stations = 0;
  };
  auto sc = std::make_shared<Sections>();
  CLI::App* sec = hull->add_subcommand("sections", "Half sections at a draft (section axes, z up from the waterline)");
  sc->input.add_options(sec);
  sec->add_option("--draft", sc->draft, "Draft above the baseline at mid-length [m]")->required();
  sec->add_option("--trim", sc->trim_deg, "Trim [deg], positive bow down");
  sec->add_option("--stations", sc->stations, "Resample to N stations refined towards the ends")->check(CLI::Range(0, hullgen::kMaxGeneratedStations));
  sec->add_option("-o,--output", sc->output, "Output CSV x,y,z (default: standard output)");
  sec->callback([&action, sc] {
    action = [sc] {
      core::check::positive(sc->draft, "--draft");
      if (sc->stations > 0) sc->input.mesh_stations = sc->stations;  // a mesh is sliced there directly
      hullgen::Hull h = sc->input.read();
      if (sc->stations > 0 && !sc->input.is_mesh()) h = hullgen::resample_stations(h, sc->stations);
      const hullgen::FloatingPosition pos{sc->draft, sc->trim_deg * core::kPi / 180.0, 0.5 * (h.x_aft() + h.x_fore())};
      std::ostringstream out;
      out << "# half sections: x forward from the file's origin, y half-breadth, z up from the local waterline [m]\nx,y,z\n";
      for (const auto& s : naming_the_draft_option(h, [&] { return hullgen::cut_sections(h, pos); }))
        for (const auto& p : s.points) out << csv_number(s.x) << ',' << csv_number(p.y) << ',' << csv_number(p.z) << '\n';
      emit(sc->output, out.str());
    };
  });

  struct MeshExport {
    HullInput input;
    std::string output;
    double draft = 0;
  };
  auto mx = std::make_shared<MeshExport>();
  CLI::App* msh = hull->add_subcommand("mesh", "The hull as a panel mesh: WAMIT .gdf, Nemoh .dat or STL");
  mx->input.add_options(msh);
  msh->add_option("-o,--output", mx->output, "Output .gdf, .dat or .stl")->required();
  msh->add_option("--draft", mx->draft, "Wetted surface only, clipped at this draft, z up from the waterline [m]");
  msh->callback([&action, mx, msh] {
    action = [mx, msh] {
      hullgen::format_panel_mesh({}, mx->output);  // refuses an unknown type before any work
      hullgen::TriangleMesh m = mx->input.read_mesh();
      if (msh->count("--draft")) {
        core::check::positive(mx->draft, "--draft");
        double top = -INFINITY;
        for (const auto& v : m.vertices) top = std::max(top, v[2]);
        if (!(mx->draft < top))
          throw core::InputError("--draft", "", "value " + core::check::number(mx->draft) + " m is at or above the deck (top of the hull at z = " +
                                                    core::check::number(top) + " m): no waterline to clip at");
        m = hullgen::wetted_surface(m, {mx->draft, 0.0, 0.0});
        for (auto& v : m.vertices) v[2] -= mx->draft;
      }
      emit(mx->output, hullgen::format_panel_mesh(m, mx->output));
    };
  });
}

}  // namespace seakeep::cli
