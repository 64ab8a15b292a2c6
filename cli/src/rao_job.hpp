// The RAO job of `seakeep rao`: case file -> hull -> floating position and hydrostatics ->
// sectional database -> STF strip theory -> equations of motion -> output tables. The tables are
// built in memory and written only when all are complete (no partial results).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "case_file.hpp"

namespace seakeep::cli {

struct RaoOutputs {
  std::map<std::string, std::string> files;  // file name -> content
  std::vector<std::string> warnings;
  double seconds_database = 0.0, seconds_solve = 0.0;
};

// progress(done, total, phase) is called from the calling thread only; phase is "sections"
// (stations of the sectional database) or "conditions" (speed, heading, frequency).
using RaoProgress = std::function<void(int, int, const char*)>;
RaoOutputs run_rao_case(const CaseFile& c, int threads, const RaoProgress& progress = {});

// Writes every file into `directory` (created if needed), each atomically.
void write_outputs(const RaoOutputs& outputs, const std::string& directory);

}  // namespace seakeep::cli
