// seakeep hull fair FILE -o faired.csv [--stations N] [--points M] [--smoothing L]: fits a
// smooth B-spline surface to noisy or sparse offsets (hullgen/fairing.hpp) and writes the faired
// offsets; reports the fit residual (docs/hull_formats.md, "Fairing").
#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "hull_input.hpp"
#include "output.hpp"
#include "seakeep/hullgen/fairing.hpp"
#include "seakeep/hullgen/parametric.hpp"
#include "seakeep/hullgen/offsets_file.hpp"

namespace seakeep::cli {

void register_hull_fair(CLI::App& hull, Action& action) {
  struct Fair {
    HullInput input;
    std::string output;
    hullgen::FairingOptions options;
  };
  auto f = std::make_shared<Fair>();
  CLI::App* fair = hull.add_subcommand("fair", "Fair noisy or sparse offsets with a smoothing B-spline surface");
  f->input.add_options(fair);
  fair->add_option("-o,--output", f->output, "Faired offsets (.csv long CSV, .offsets native; default: standard output)");
  fair->add_option("--stations", f->options.stations, "Output stations refined towards the ends (default: the input's)")->check(CLI::Range(0, hullgen::kMaxGeneratedStations));
  fair->add_option("--points", f->options.points, "Output points per station, keel to deck (default 41)")->check(CLI::Range(0, hullgen::kMaxGeneratedStations));
  fair->add_option("--smoothing", f->options.smoothing, "Roughness weight lambda, nondimensional (default 1e-8)");
  fair->add_option("--intervals-x", f->options.intervals_x, "B-spline intervals along x (default (stations - 1) / 4)");
  fair->add_option("--intervals-z", f->options.intervals_z, "B-spline intervals along z (default (points - 1) / 4)");
  fair->callback([&action, f] {
    action = [f] {
      const hullgen::Hull h = f->input.read();
      const hullgen::FairingResult r = hullgen::fair_hull(h, f->options);
      const std::string content = hullgen::format_offsets_for(f->output, r.hull);
      std::ostringstream report;
      report << "# fairing residual (fit minus input half-breadths)\nquantity,value,unit\n"
             << "data_points," << r.data_points << ",-\n"
             << "coefficients," << r.coefficients << ",-\n"
             << "rms_residual," << csv_number(r.rms_residual) << ",m\n"
             << "max_residual," << csv_number(r.max_residual) << ",m\n";
      emit(f->output, content);
      // The report goes to standard output unless the offsets do.
      (f->output.empty() || f->output == "-" ? std::cerr : std::cout) << report.str();
    };
  });
}

}  // namespace seakeep::cli
