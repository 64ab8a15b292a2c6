// seakeep envelope CASE.toml --yields KT,... --ranges M,... --headings DEG,... [--speeds U,...]
// [--depth D] [--burst-depth Z] [--criteria FILE.toml] [--duration T] [--dt DT] [--threads N]
// -o OUTDIR: the explosion-wave vulnerability envelope (issue 18; docs/envelope.md). The study is
// seakeeping::run_envelope over the time-domain simulator; this file parses the options and
// writes envelope.csv, summary.json, the worst run's time histories per yield and a polar figure
// of the safe stand-offs per yield and speed (compare::write_polar_figure), all in one staged
// folder.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "args.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "seakeep/core/atomic_file.hpp"
#include "seakeep/compare/polar_figure.hpp"
#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/seakeeping/case_file.hpp"
#include "seakeep/seakeeping/envelope.hpp"
#include "seakeep/seakeeping/envelope_criteria.hpp"
#include "seakeep/seakeeping/simulation.hpp"
#include "seakeep/waves/explosion.hpp"

namespace seakeep::cli {

namespace {

namespace fs = std::filesystem;

struct EnvelopeArgs {
  std::string case_file, yields, ranges, headings, speeds = "0", criteria, output;
  std::optional<double> depth, burst_depth, duration;
  double dt = 0.05;
  std::string integrator = "rk4";
  double max_duration = 1200.0;
  int threads = 0;
};

// "a,b,c" -> numbers; InputError naming the option for an empty list or a bad number.
std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  if (text.find_first_not_of(" \t") == std::string::npos) throw core::InputError(option, "", "give at least one value");
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, comma - start);
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    out.push_back(parse_double(item, option));
    start = comma + 1;
  }
  return out;
}

// The time-domain simulator of the case (seakeeping::simulate, docs/simulation.md), with the
// craft's set-up shared by the runs of each speed.
seakeeping::Simulator make_simulator(const seakeeping::RaoCase& c) {
  auto session = std::make_shared<const seakeeping::SimulationSession>(c);
  return [session](const seakeeping::SimulationRequest& q) { return session->run(q); };
}

// Polar figure of the safe stand-offs of one yield and speed against heading: survival and
// operability curves; headings where no computed stand-off is safe are drawn just outside the
// largest one.
void draw_safe_stand_offs(const seakeeping::EnvelopeResult& r, double yield, double speed, const fs::path& stem) {
  const double largest = *std::max_element(r.study.ranges.begin(), r.study.ranges.end());
  compare::PolarCurve survival{"survival", {}, {}}, operability{"operability", {}, {}};
  for (const auto& s : r.safe_stand_offs)
    if (s.yield_kt == yield && s.speed == speed) {
      const double deg = std::stod(csv_number(s.heading * 180.0 / core::kPi));
      survival.heading_deg.push_back(deg);
      operability.heading_deg.push_back(deg);
      survival.radius.push_back(std::isfinite(s.survival) ? s.survival : 1.1 * largest);
      operability.radius.push_back(std::isfinite(s.operability) ? s.operability : 1.1 * largest);
    }
  // one curve around the headings in increasing order
  auto sort_curve = [](compare::PolarCurve& c) {
    std::vector<std::size_t> order(c.heading_deg.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.heading_deg[a] < c.heading_deg[b]; });
    compare::PolarCurve s{c.label, {}, {}};
    for (std::size_t i : order) {
      s.heading_deg.push_back(c.heading_deg[i]);
      s.radius.push_back(c.radius[i]);
    }
    c = s;
  };
  sort_curve(survival);
  sort_curve(operability);
  compare::write_polar_figure({survival, operability}, "safe stand-off [m]",
                              "Safe stand-off, " + csv_number(yield) + " kt, U " + csv_number(speed) + " m/s", stem.string(),
                              largest);
}

void run_envelope_command(const EnvelopeArgs& a) {
  seakeeping::EnvelopeStudy s;
  s.yields_kt = parse_list(a.yields, "--yields");
  s.ranges = parse_list(a.ranges, "--ranges");
  for (double h : parse_list(a.headings, "--headings")) s.headings.push_back(h * core::kPi / 180.0);
  s.speeds = parse_list(a.speeds, "--speeds");
  if (a.depth) s.depth = *a.depth;
  s.burst_depth = a.burst_depth;
  s.duration = a.duration;
  s.dt = a.dt;
  s.integrator = a.integrator;
  s.max_duration = a.max_duration;
  s.threads = a.threads;
  s.validate();
  const seakeeping::EnvelopeCriteria criteria =
      a.criteria.empty() ? seakeeping::default_envelope_criteria() : seakeeping::read_envelope_criteria(a.criteria);
  // Every run's wave: refusals of the explosion correlations (yield, depths) before any simulation,
  // and of the shallow regime, whose solitary-wave correlation gives simulate() no crater.
  for (double w : s.yields_kt) {
    waves::ExplosionInput in;
    in.yield_kt = w;
    in.water_depth = s.depth;
    in.burst_depth = s.burst_depth;
    if (waves::explosion_source(in).regime == waves::DepthRegime::Shallow)
      throw core::InputError("--depth", "depth", "shallow water for " + csv_number(w) +
                                                     " kt: no crater model for the exact field (seakeep simulate --wave solitary)");
  }
  for (const auto& p : seakeeping::envelope_matrix(s)) (void)seakeeping::explosion_timing(s, p);
  const seakeeping::RaoCase c = seakeeping::read_case_file(a.case_file);
  const seakeeping::EnvelopeResult r =
      seakeeping::run_envelope(s, criteria, make_simulator(c), terminal_progress("seakeep envelope"));

  std::vector<std::pair<std::string, std::string>> files = {
      {"envelope.csv", seakeeping::envelope_csv(r)},
      {"summary.json", seakeeping::envelope_summary_json(r, a.case_file)}};
  for (std::size_t y = 0; y < s.yields_kt.size(); ++y)
    files.emplace_back("worst_" + csv_number(s.yields_kt[y]) + "kt.csv", seakeeping::simulation_csv(r.worst_history[y]));
  core::StagedDirectory stage(a.output);
  for (const auto& f : files) stage.write(f.first, f.second);
  for (double yield : s.yields_kt)
    for (double speed : s.speeds)
      draw_safe_stand_offs(r, yield, speed, stage.path() / ("safe_standoff_" + csv_number(yield) + "kt_U" + csv_number(speed)));
  stage.commit();
  std::size_t counts[3] = {0, 0, 0};
  for (const auto& run : r.runs) ++counts[static_cast<int>(run.assessment.verdict)];
  std::cerr << "seakeep envelope: " << r.runs.size() << " runs (" << counts[0] << " safe, " << counts[1]
            << " operability exceeded, " << counts[2] << " survival exceeded) written to " << a.output << "\n";
}

}  // namespace

void register_envelope(CLI::App& app, Action& action) {
  auto a = std::make_shared<EnvelopeArgs>();
  CLI::App* cmd = app.add_subcommand("envelope", "Explosion-wave vulnerability envelope over yield, stand-off, heading and speed");
  cmd->add_option("case", a->case_file, "Case file (TOML, docs/case_file.md)")->required();
  cmd->add_option("--yields", a->yields, "Yields [kt TNT], comma-separated")->required();
  cmd->add_option("--ranges", a->ranges, "Stand-offs from the burst to G at the burst [m], comma-separated")->required();
  cmd->add_option("--headings", a->headings, "Wave headings [deg], 180 = head seas, comma-separated")->required();
  cmd->add_option("--speeds", a->speeds, "Craft speeds [m/s], comma-separated (default 0: hovering)");
  cmd->add_option("--depth", a->depth, "Water depth [m] (default: deep water)");
  cmd->add_option("--burst-depth", a->burst_depth, "Burst depth [m], negative below the surface (default: the correlations')");
  cmd->add_option("--criteria", a->criteria, "Criteria TOML (docs/envelope.md; default: the cited defaults)");
  cmd->add_option("--duration", a->duration, "Simulated time per run [s] (default: from the waves' arrival, docs/envelope.md)");
  cmd->add_option("--dt", a->dt, "Output step, and the fixed step of rk4 [s] (default 0.05)");
  cmd->add_option("--max-duration", a->max_duration, "Longest simulated time of a run without --duration [s] (default 1200)");
  cmd->add_option("--integrator", a->integrator, "rk4 (fixed step, default) or dopri5 (adaptive)")
      ->check(CLI::IsMember({"rk4", "dopri5"}));
  cmd->add_option("--threads", a->threads, "Worker threads over runs (default: all cores)")->check(CLI::Range(0, 256));
  cmd->add_option("-o,--output", a->output, "Output directory (envelope.csv, summary.json, worst_*kt.csv, figures)")->required();
  cmd->callback([&action, a] { action = [a] { run_envelope_command(*a); }; });
}

}  // namespace seakeep::cli
