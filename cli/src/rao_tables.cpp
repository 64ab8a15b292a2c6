#include "rao_tables.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::cli {

namespace {

using Complex = std::complex<double>;

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(trim(item));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// One response being collected: (heading [deg], omega) -> value.
struct Collected {
  std::map<std::pair<double, double>, Complex> values;
};

struct Collector {
  std::vector<std::string> order;
  std::map<std::string, Collected> by_name;
  std::vector<double> speeds;

  void add_speed(double u) {
    if (std::find(speeds.begin(), speeds.end(), u) == speeds.end()) speeds.push_back(u);
  }
  void add(const std::string& name, double heading, double omega, Complex v, const std::string& where) {
    auto [it, fresh] = by_name.try_emplace(name);
    if (fresh) order.push_back(name);
    if (!it->second.values.emplace(std::make_pair(heading, omega), v).second)
      throw core::InputError(where, name, "repeats heading " + core::check::number(heading) + " deg, omega " +
                                              core::check::number(omega) + " rad/s");
  }
};

// Parses a table with the given required columns; calls row(fields, where) for every data row.
template <class Row>
void parse_table(const std::string& text, const std::string& source, const std::vector<std::string>& required, Row row) {
  std::istringstream in(text);
  std::string line;
  long number = 0;
  std::vector<std::size_t> index;
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto fields = split(t);
    const std::string where = source + ":" + std::to_string(number);
    if (index.empty()) {
      for (const auto& name : required) {
        const auto it = std::find(fields.begin(), fields.end(), name);
        if (it == fields.end()) throw core::InputError(where, name, "column missing from the header");
        index.push_back(static_cast<std::size_t>(it - fields.begin()));
      }
      width = fields.size();
      continue;
    }
    if (fields.size() != width)
      throw core::InputError(where, "", std::to_string(fields.size()) + " fields where the header has " + std::to_string(width));
    std::vector<std::string> picked;
    for (std::size_t i : index) picked.push_back(fields[i]);
    row(picked, where);
  }
  if (index.empty()) throw core::InputError(source, "", "no header line");
}

double number(const std::string& text, const std::string& where, const std::string& column) {
  double v = 0.0;
  const char* last = text.data() + text.size();
  auto [end, ec] = std::from_chars(text.data(), last, v);
  if (text.empty() || ec != std::errc() || end != last || !std::isfinite(v))
    throw core::InputError(where, column, "'" + text + "' is not a finite number");
  return v;
}

bool same_speed(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

// amplitude, phase [deg] -> H in the waves convention (conjugated for omega_e < 0).
Complex value(double amplitude, double phase_deg, double omega_e, const std::string& where) {
  if (amplitude < 0.0) throw core::InputError(where, "amplitude", "must be non-negative");
  const Complex h = std::polar(amplitude, phase_deg * core::kPi / 180.0);
  return omega_e < 0.0 ? std::conj(h) : h;
}

waves::TransferFunction build(const std::string& name, const Collected& c, double speed, const std::string& source) {
  std::vector<double> headings, omegas;
  for (const auto& [key, v] : c.values) {
    headings.push_back(key.first);
    omegas.push_back(key.second);
  }
  std::sort(headings.begin(), headings.end());
  headings.erase(std::unique(headings.begin(), headings.end()), headings.end());
  std::sort(omegas.begin(), omegas.end());
  omegas.erase(std::unique(omegas.begin(), omegas.end()), omegas.end());
  if (headings.size() * omegas.size() != c.values.size())
    throw core::InputError(source, name, "is not given at every heading and frequency of the table (" +
                                             std::to_string(c.values.size()) + " of " +
                                             std::to_string(headings.size() * omegas.size()) + " values)");
  waves::TransferFunction t;
  t.name = name;
  t.speed = speed;
  t.omega = omegas;
  for (double h : headings) t.heading.push_back(h * core::kPi / 180.0);
  for (double h : headings)
    for (double w : omegas) t.values.push_back(c.values.at({h, w}));
  t.validate();
  return t;
}

}  // namespace

RaoTransferFunctions read_rao_transfer_functions(const RaoTableText& text, std::optional<double> speed) {
  if (speed) core::check::non_negative(*speed, "speed", "--speed");
  // First pass: the speeds present, so that one can be chosen.
  Collector all;
  parse_table(text.rao_csv, text.rao_source, {"speed"},
              [&](const std::vector<std::string>& f, const std::string& where) { all.add_speed(number(f[0], where, "speed")); });
  if (all.speeds.empty()) throw core::InputError(text.rao_source, "", "has no rows");
  std::sort(all.speeds.begin(), all.speeds.end());
  std::string listed;
  for (double u : all.speeds) listed += (listed.empty() ? "" : ", ") + core::check::number(u);
  double u = all.speeds.front();
  if (!speed && all.speeds.size() > 1)
    throw core::InputError(text.rao_source, "speed", "the tables hold several speeds (" + listed + " m/s): choose one with --speed");
  if (speed) {
    const auto it = std::find_if(all.speeds.begin(), all.speeds.end(), [&](double v) { return same_speed(v, *speed); });
    if (it == all.speeds.end())
      throw core::InputError(text.rao_source, "speed", "no rows for " + core::check::number(*speed) + " m/s (the tables hold " +
                                                           listed + " m/s)");
    u = *it;
  }

  Collector modes, accelerations, points;
  parse_table(text.rao_csv, text.rao_source, {"speed", "heading", "omega", "omega_e", "mode", "amplitude", "phase"},
              [&](const std::vector<std::string>& f, const std::string& where) {
                if (!same_speed(number(f[0], where, "speed"), u)) return;
                const double mu = number(f[1], where, "heading"), w = number(f[2], where, "omega");
                const double we = number(f[3], where, "omega_e");
                if (f[4].empty()) throw core::InputError(where, "mode", "is empty");
                const Complex h = value(number(f[5], where, "amplitude"), number(f[6], where, "phase"), we, where);
                modes.add(f[4], mu, w, h, where);
                accelerations.add(f[4] + "_acceleration", mu, w, -we * we * h, where);
              });
  if (!text.points_csv.empty())
    parse_table(text.points_csv, text.points_source,
                {"speed", "heading", "omega", "omega_e", "point", "quantity", "amplitude", "phase"},
                [&](const std::vector<std::string>& f, const std::string& where) {
                  if (!same_speed(number(f[0], where, "speed"), u)) return;
                  const double mu = number(f[1], where, "heading"), w = number(f[2], where, "omega");
                  const double we = number(f[3], where, "omega_e");
                  if (f[4].empty() || f[5].empty()) throw core::InputError(where, f[4].empty() ? "point" : "quantity", "is empty");
                  points.add(f[5] + "@" + f[4], mu, w, value(number(f[6], where, "amplitude"), number(f[7], where, "phase"), we, where),
                             where);
                });

  RaoTransferFunctions out;
  out.speed = u;
  out.speeds = all.speeds;
  for (const Collector* c : {&modes, &accelerations})
    for (const auto& name : c->order) out.responses.push_back(build(name, c->by_name.at(name), u, text.rao_source));
  for (const auto& name : points.order) out.responses.push_back(build(name, points.by_name.at(name), u, text.points_source));
  return out;
}

RaoTableText read_rao_directory(const std::string& directory) {
  namespace fs = std::filesystem;
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw core::InputError(p.string(), "", "cannot be read");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const fs::path dir(directory);
  if (!fs::is_directory(dir)) throw core::InputError(directory, "", "is not a directory (an output of seakeep rao)");
  RaoTableText t;
  t.rao_source = (dir / "rao.csv").string();
  if (!fs::exists(dir / "rao.csv")) throw core::InputError(t.rao_source, "", "missing: the directory holds no RAO table");
  t.rao_csv = slurp(dir / "rao.csv");
  if (fs::exists(dir / "points.csv")) {
    t.points_source = (dir / "points.csv").string();
    t.points_csv = slurp(dir / "points.csv");
  }
  return t;
}

}  // namespace seakeep::cli
