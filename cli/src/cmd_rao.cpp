// seakeep rao CASE.toml -o OUTDIR [--threads N]: RAO tables of a hull by STF strip theory.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "output.hpp"
#include "rao_job.hpp"

namespace seakeep::cli {

void register_rao(CLI::App& app, Action& action) {
  struct Args {
    std::string case_file, output;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("rao", "RAO tables of a hull by Salvesen-Tuck-Faltinsen strip theory");
  cmd->add_option("case", args->case_file, "Case file (TOML, docs/case_file.md)")->required();
  cmd->add_option("-o,--output", args->output, "Output directory")->required();
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")->check(CLI::Range(0, 256));
  cmd->callback([&action, args] {
    action = [args] {
      const CaseFile c = read_case_file(args->case_file);
      RaoProgress progress;
      if (stderr_is_terminal())
        progress = [](int done, int total, const char* phase) {
          progress_bar(static_cast<std::size_t>(done), static_cast<std::size_t>(total), phase);
        };
      const RaoOutputs outputs = run_rao_case(c, args->threads, progress);
      for (const auto& w : outputs.warnings) std::cerr << "seakeep: warning: " << w << "\n";
      write_outputs(outputs, args->output);
      std::cerr << "seakeep rao: wrote " << outputs.files.size() << " files to " << args->output << " (sections "
                << outputs.seconds_database << " s, strip theory and motions " << outputs.seconds_solve << " s)\n";
    };
  });
}

}  // namespace seakeep::cli
