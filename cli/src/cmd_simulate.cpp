// seakeep simulate CASE.toml --wave regular|solitary|explosion|irregular|calm [wave options]
// --speed U --heading DEG --duration T --dt DT [--ramp-cycles N] [--integrator dopri5|rk4]
// [--memory cummins|constant] -o ts.csv: the nonlinear time-domain simulation of a craft through
// a wave train (seakeeping/simulation.hpp, docs/simulation.md; issue 18). Options are checked
// against the wave kind: an option another kind needs is refused by name (InputError, exit 2).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "output.hpp"
#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/number_format.hpp"
#include "seakeep/seakeeping/case_file.hpp"
#include "seakeep/seakeeping/simulation.hpp"

namespace seakeep::cli {

namespace {

struct SimulateArgs {
  std::string case_file, output, wave = "regular", spectrum = "jonswap", integrator = "dopri5", memory = "cummins";
  std::string kernel_table;
  double height = 0.0, period = 0.0, depth = 0.0, crest_time = 0.0, yield_kt = 0.0, range = 0.0, burst_depth = 0.0;
  double hs = 0.0, tp = 0.0, gamma = 3.3, speed = 0.0, heading = 180.0, duration = 0.0, dt = 0.0, ramp_cycles = 3.0, start = 0.0;
  double constant_omega = 0.0, course_period = 20.0;
  unsigned seed = 1;
  int threads = 0;
};

// Options that belong to each wave kind; any other kind's option given is an error naming it.
const std::vector<std::pair<std::string, std::vector<std::string>>>& wave_options() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> o{
      {"calm", {}},
      {"regular", {"--height", "--period", "--ramp-cycles"}},
      {"solitary", {"--height", "--depth", "--crest-time"}},
      {"explosion", {"--yield", "--range", "--burst-depth", "--depth"}},
      {"irregular", {"--spectrum", "--hs", "--tp", "--gamma", "--seed", "--ramp-cycles"}}};
  return o;
}

void require(const CLI::App& cmd, const std::string& option, const std::string& wave) {
  if (cmd.count(option) == 0) throw core::InputError(option, "", "is required with --wave " + wave);
}

void run_simulate(const SimulateArgs& a, const CLI::App& cmd) {
  std::vector<std::string> allowed;
  for (const auto& [kind, names] : wave_options())
    if (kind == a.wave) allowed = names;
  for (const auto& [kind, names] : wave_options())
    for (const auto& n : names)
      if (cmd.count(n) && std::find(allowed.begin(), allowed.end(), n) == allowed.end())
        throw core::InputError(n, "", "does not apply to --wave " + a.wave);

  seakeeping::SimulationRequest q;
  seakeeping::WaveTrain& w = q.wave;
  if (a.wave == "calm") {
    w.kind = seakeeping::WaveTrain::Kind::Calm;
  } else if (a.wave == "regular") {
    w.kind = seakeeping::WaveTrain::Kind::Regular;
    require(cmd, "--height", a.wave);
    require(cmd, "--period", a.wave);
  } else if (a.wave == "solitary") {
    w.kind = seakeeping::WaveTrain::Kind::Solitary;
    require(cmd, "--height", a.wave);
    require(cmd, "--depth", a.wave);
    require(cmd, "--crest-time", a.wave);
  } else if (a.wave == "explosion") {
    w.kind = seakeeping::WaveTrain::Kind::Explosion;
    require(cmd, "--yield", a.wave);
    require(cmd, "--range", a.wave);
  } else {
    w.kind = seakeeping::WaveTrain::Kind::Irregular;
    require(cmd, "--hs", a.wave);
    require(cmd, "--tp", a.wave);
  }
  w.height = a.height;
  w.period = a.period;
  if (cmd.count("--ramp-cycles")) w.ramp_cycles = a.ramp_cycles;
  if (cmd.count("--depth")) w.depth = a.depth;
  w.crest_time = a.crest_time;
  w.yield_kt = a.yield_kt;
  w.range = a.range;
  if (cmd.count("--burst-depth")) w.burst_depth = a.burst_depth;
  w.spectrum = a.spectrum;
  w.hs = a.hs;
  w.tp = a.tp;
  w.gamma = a.gamma;
  w.seed = a.seed;
  q.speed = a.speed;
  q.heading = a.heading * core::kPi / 180.0;
  q.duration = a.duration;
  q.start_time = a.start;
  q.dt = a.dt;
  q.integrator = a.integrator;
  q.memory = a.memory;
  if (cmd.count("--constant-omega")) q.constant_omega = a.constant_omega;
  q.threads = a.threads;
  q.course_keeping_period = a.course_period;
  q.kernel_table = a.kernel_table;

  const seakeeping::RaoCase c = seakeeping::read_case_file(a.case_file);
  seakeeping::SimulationResult r;
  try {
    r = seakeeping::simulate(c, q);
  } catch (const core::InputError& e) {
    // A request field refused by simulate(): name the command-line option instead.
    if (e.where() != "simulate") throw;
    std::string option = "--" + (e.field() == "yield_kt" ? std::string("yield") : e.field());
    for (char& ch : option)
      if (ch == '_') ch = '-';
    const std::string what = e.what(), prefix = "simulate: field '" + e.field() + "': ";
    throw core::InputError(option, "", what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
  }
  for (const auto& s : r.warnings) std::cerr << "seakeep: warning: " << s << "\n";
  for (const auto& s : r.events) std::cerr << "seakeep simulate: event: " << s << "\n";

  std::string out;
  out.reserve(r.rows.size() * r.columns.size() * 14 + 512);
  // The header line comes first (the command-line contract: a header starting "t,"); units
  // are those of docs/simulation.md.
  for (std::size_t j = 0; j < r.columns.size(); ++j) out += (j ? "," : "") + r.columns[j];
  out += '\n';
  for (const auto& row : r.rows) {
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (j) out += ',';
      out += core::csv_number(row[j]);
    }
    out += '\n';
  }
  emit(a.output, out);
  std::cerr << "seakeep simulate: " << r.rows.size() << " steps written to " << a.output << "\n";
}

}  // namespace

void register_simulate(CLI::App& app, Action& action) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "Nonlinear time-domain simulation of a craft through a wave train (docs/simulation.md)");
  cmd->add_option("case", a->case_file, "Case file (TOML, docs/case_file.md)")->required();
  cmd->add_option("--wave", a->wave, "regular (default), solitary, explosion, irregular or calm")
      ->check(CLI::IsMember({"regular", "solitary", "explosion", "irregular", "calm"}));
  cmd->add_option("--height", a->height, "Wave height H [m] (regular: 2 amplitude; solitary: crest above still water)");
  cmd->add_option("--period", a->period, "Regular wave period [s]");
  cmd->add_option("--ramp-cycles", a->ramp_cycles, "Encounter periods (irregular: peak periods) of the switch-on ramp (default 3)");
  cmd->add_option("--depth", a->depth, "Water depth [m] (solitary: required; explosion: default deep)");
  cmd->add_option("--crest-time", a->crest_time, "Time at which the solitary crest passes G [s]");
  cmd->add_option("--yield", a->yield_kt, "Explosion yield [kt TNT]");
  cmd->add_option("--range", a->range, "Stand-off from the burst to G at t = 0 [m]");
  cmd->add_option("--burst-depth", a->burst_depth, "Burst depth [m], negative below the surface (default: the correlations')");
  cmd->add_option("--spectrum", a->spectrum, "jonswap (default), pierson-moskowitz or bretschneider")
      ->check(CLI::IsMember({"jonswap", "pierson-moskowitz", "bretschneider"}));
  cmd->add_option("--hs", a->hs, "Significant wave height [m]");
  cmd->add_option("--tp", a->tp, "Peak period [s]");
  cmd->add_option("--gamma", a->gamma, "JONSWAP peak enhancement (default 3.3)");
  cmd->add_option("--seed", a->seed, "Random-phase seed (default 1)");
  cmd->add_option("--speed", a->speed, "Craft speed held by the thrust [m/s]")->required();
  cmd->add_option("--heading", a->heading, "Wave heading [deg]: 180 = head seas (default 180)");
  cmd->add_option("--duration", a->duration, "Simulated time [s]")->required();
  cmd->add_option("--start", a->start, "Time of the first row on the waves' clock [s] (explosion: from the burst; default 0)");
  cmd->add_option("--dt", a->dt, "Output step, and the fixed step of rk4 [s]")->required();
  cmd->add_option("--integrator", a->integrator, "dopri5 (adaptive, default) or rk4 (fixed step, seed 000)")
      ->check(CLI::IsMember({"dopri5", "rk4"}));
  cmd->add_option("--memory", a->memory, "cummins (retardation functions, default) or constant (seed 000's coefficients)")
      ->check(CLI::IsMember({"cummins", "constant"}));
  cmd->add_option("--constant-omega", a->constant_omega, "Encounter frequency of the constant coefficients [rad/s]");
  cmd->add_option("--kernel-table", a->kernel_table,
                  "ACV kernel table (seakeep kernel tabulate) for the cushion-generated waves (docs/simulation.md)");
  cmd->add_option("--course-period", a->course_period, "Natural period of the course-keeping autopilot [s] (default 20; 0 = free yaw)");
  cmd->add_option("--threads", a->threads, "Worker threads for the set-up (default all); the result does not depend on it")
      ->check(CLI::Range(0, 256));
  cmd->add_option("-o,--output", a->output, "Output CSV, written atomically")->required();
  cmd->callback([&action, a, cmd] { action = [a, cmd] { run_simulate(*a, *cmd); }; });
}

}  // namespace seakeep::cli
