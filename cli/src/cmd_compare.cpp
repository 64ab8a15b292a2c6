// seakeep compare --predicted OUTDIR --measured tests.csv -o REPORTDIR: predicted transfer
// functions (the output directory of seakeep rao) against model tests (docs/compare.md).
// --predicted and --measured may be repeated in pairs (one hull each) for one report.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "seakeep/compare/report.hpp"
#include "seakeep/core/error.hpp"

namespace seakeep::cli {

void register_compare(CLI::App& app, Action& action) {
  struct Args {
    std::vector<std::string> predicted, measured;
    std::string output, title = "seakeep compare: transfer functions against model tests";
    bool drop_outside = false, full_scale = false;
    double froude_tolerance = 0.005;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("compare", "Compare predicted transfer functions with model tests: metrics, plots, HTML report");
  cmd->add_option("--predicted", args->predicted, "Output directory of seakeep rao (repeat, paired with --measured)")->required();
  cmd->add_option("--measured", args->measured, "Measured data, format seakeep-measured 1 (docs/compare.md)")->required();
  cmd->add_option("-o,--output", args->output, "Report directory")->required();
  cmd->add_option("--title", args->title, "Title of the report");
  cmd->add_flag("--drop-outside", args->drop_outside,
                "Leave out (and list) measured points outside the predicted frequency range instead of refusing");
  cmd->add_flag("--full-scale", args->full_scale, "Present at full scale by Froude scaling with the measured file's @scale");
  cmd->add_option("--froude-tolerance", args->froude_tolerance, "Largest Froude-number difference taken as the same condition")
      ->check(CLI::Range(0.0, 0.1));
  cmd->callback([&action, args] {
    action = [args] {
      if (args->predicted.size() != args->measured.size())
        throw core::InputError("--predicted", "", "give --predicted and --measured in pairs (" + std::to_string(args->predicted.size()) +
                                                      " and " + std::to_string(args->measured.size()) + " given)");
      compare::AlignOptions options;
      options.drop_outside = args->drop_outside;
      options.full_scale = args->full_scale;
      options.froude_tolerance = args->froude_tolerance;
      std::vector<compare::CaseComparison> cases;
      for (std::size_t i = 0; i < args->measured.size(); ++i) {
        const compare::MeasuredFile measured = compare::read_measured_file(args->measured[i]);
        const compare::PredictedSet predicted = compare::read_predicted(args->predicted[i]);
        cases.push_back(compare::compare_case(measured, predicted, options));
      }
      compare::write_report(cases, args->output, args->title);
      std::size_t curves = 0;
      for (const auto& c : cases) {
        curves += c.metrics.size();
        for (std::size_t k = 0; k < c.metrics.size(); ++k)
          if (c.metrics[k].outside)
            std::cerr << "seakeep: warning: " << c.meta.case_name << " " << c.alignment.curves[k].column << ": "
                      << c.metrics[k].outside << " measured point(s) outside the predicted range left out\n";
      }
      std::cerr << "seakeep compare: " << curves << " curves in " << cases.size() << " case(s); report in " << args->output
                << "/report.html\n";
    };
  });
}

}  // namespace seakeep::cli
