// The comparison report of `seakeep compare` (docs/compare.md, Report): summary tables as
// Markdown, CSV and JSON, the aligned points as CSV, one figure per curve (SVG and PNG) and
// report.html that gathers them. Everything is rendered in a staging directory and moved into
// place only when complete.
#pragma once

#include <string>
#include <vector>

#include "seakeep/compare/align.hpp"
#include "seakeep/compare/metrics.hpp"

namespace seakeep::compare {

struct CaseComparison {
  std::string measured_file, predicted_dir;
  MeasuredMetadata meta;
  Alignment alignment;
  std::vector<CurveMetrics> metrics;  // one per alignment.curves
};

// Aligns and measures one measured file against one prediction.
CaseComparison compare_case(const MeasuredFile& measured, const PredictedSet& predicted, const AlignOptions& options);

std::string summary_csv(const std::vector<CaseComparison>& cases);
std::string summary_markdown(const std::vector<CaseComparison>& cases);
std::string summary_json(const std::vector<CaseComparison>& cases);
std::string points_csv(const std::vector<CaseComparison>& cases);

// File stem of curve k of case c inside plots/ (for the tables and the page).
std::string plot_stem(const CaseComparison& c, std::size_t k);

// Writes summary.{md,csv,json}, points.csv, plots/*.{svg,png} and report.html into `directory`.
void write_report(const std::vector<CaseComparison>& cases, const std::string& directory, const std::string& title);

}  // namespace seakeep::compare
