#include "case_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <toml++/toml.h>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/toml_text.hpp"
#include "seakeep/core/validate.hpp"
#include "seakeep/hullgen/offsets_file.hpp"
#include "foil_case_toml.hpp"
#include "seakeep/hullgen/offsets_io.hpp"

namespace seakeep::cli {

namespace {

using core::InputError;

class Reader {
 public:
  Reader(std::string path, const toml::table& root) : path_(std::move(path)), root_(root) {}

  std::string where(const toml::node* node) const {
    return node ? core::file_line(path_, static_cast<long>(node->source().begin.line)) : path_;
  }

  // Refuses keys that are not in `allowed` (a misspelt key must not be silently ignored).
  void only(const toml::table& table, const std::string& section, const std::set<std::string>& allowed) const {
    for (const auto& [key, node] : table) {
      const std::string k(key.str());
      if (!allowed.count(k))
        throw InputError(where(&node), section.empty() ? k : section + "." + k, "unknown key");
    }
  }

  const toml::table* table(const std::string& name, bool required) const {
    const toml::node* node = root_.get(name);
    if (!node) {
      if (required) throw InputError(path_, name, "required table [" + name + "] is missing");
      return nullptr;
    }
    if (!node->is_table()) throw InputError(where(node), name, "must be a table");
    return node->as_table();
  }

  std::optional<double> number(const toml::table* t, const std::string& section, const std::string& key) const {
    if (!t) return std::nullopt;
    const toml::node* node = t->get(key);
    if (!node) return std::nullopt;
    const auto v = node->value<double>();
    if (!v || node->is_boolean()) throw InputError(where(node), section + "." + key, "must be a number");
    core::check::finite(*v, section + "." + key, where(node));
    return *v;
  }

  double required_number(const toml::table* t, const std::string& section, const std::string& key) const {
    const auto v = number(t, section, key);
    if (!v) throw InputError(where(t), section + "." + key, "required key is missing");
    return *v;
  }

  std::optional<std::string> text(const toml::table* t, const std::string& section, const std::string& key) const {
    if (!t) return std::nullopt;
    const toml::node* node = t->get(key);
    if (!node) return std::nullopt;
    const auto v = node->value<std::string>();
    if (!v) throw InputError(where(node), section + "." + key, "must be a string");
    return *v;
  }

  std::optional<bool> boolean(const toml::table* t, const std::string& section, const std::string& key) const {
    if (!t) return std::nullopt;
    const toml::node* node = t->get(key);
    if (!node) return std::nullopt;
    const auto v = node->value<bool>();
    if (!v || !node->is_boolean()) throw InputError(where(node), section + "." + key, "must be true or false");
    return *v;
  }

  std::optional<std::vector<double>> numbers(const toml::table* t, const std::string& section, const std::string& key) const {
    if (!t) return std::nullopt;
    const toml::node* node = t->get(key);
    if (!node) return std::nullopt;
    const toml::array* a = node->as_array();
    if (!a || a->empty()) throw InputError(where(node), section + "." + key, "must be a non-empty array of numbers");
    std::vector<double> out;
    for (const auto& item : *a) {
      const auto v = item.value<double>();
      if (!v || item.is_boolean()) throw InputError(where(&item), section + "." + key, "must hold numbers only");
      core::check::finite(*v, section + "." + key, where(&item));
      out.push_back(*v);
    }
    return out;
  }

  const toml::node* node(const toml::table* t, const std::string& key) const { return t ? t->get(key) : nullptr; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  const toml::table& root_;
};

int to_count(double v, const std::string& key, const std::string& where, int minimum) {
  if (v != std::floor(v) || v < minimum || v > 1e6)
    throw InputError(where, key, "value " + core::check::number(v) + " must be a whole number >= " + std::to_string(minimum));
  return static_cast<int>(v);
}

}  // namespace

CaseFile read_case_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file for reading");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_case_text(text, path);
}

CaseFile parse_case_text(const std::string& text, const std::string& path) {
  toml::table root;
  try {
    core::check_toml_ascii(text, path);
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(core::file_line(path, static_cast<long>(e.source().begin.line)), "",
                     "TOML syntax: " + std::string(e.description()));
  }
  const Reader r(path, root);
  r.only(root, "", {"hull", "loading", "conditions", "fluid", "sections", "strip", "damping", "external", "output", "foils"});
  CaseFile c;
  c.path = path;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();

  // [hull]
  const toml::table* hull = r.table("hull", true);
  r.only(*hull, "hull", {"offsets", "mesh", "up", "units", "format", "generator", "stations", "length", "beam", "draft", "depth", "a2", "alpha"});
  const auto offsets = r.text(hull, "hull", "offsets");
  const auto generator = r.text(hull, "hull", "generator");
  const auto mesh = r.text(hull, "hull", "mesh");
  if (offsets.has_value() + generator.has_value() + mesh.has_value() != 1)
    throw InputError(r.where(hull), "hull", "give exactly one of hull.offsets, hull.mesh and hull.generator");
  if (mesh) {
    c.mesh = (folder / *mesh).string();
    c.mesh_up = r.text(hull, "hull", "up").value_or("auto");
    if (c.mesh_up != "auto" && c.mesh_up != "z" && c.mesh_up != "y")
      throw InputError(r.where(r.node(hull, "up")), "hull.up", "'" + c.mesh_up + "' is not auto, z or y");
  } else if (r.node(hull, "up")) {
    throw InputError(r.where(r.node(hull, "up")), "hull.up", "applies to a mesh only");
  }
  if (offsets || mesh) {
    if (offsets) c.offsets = (folder / *offsets).string();
    c.units_given = r.node(hull, "units") != nullptr;
    c.unit_scale = hullgen::length_unit_scale(r.text(hull, "hull", "units").value_or("m"));
    if (const auto f = r.text(hull, "hull", "format")) {
      if (mesh) throw InputError(r.where(r.node(hull, "format")), "hull.format", "applies to hull.offsets only");
      hullgen::offsets_format(*f, r.where(r.node(hull, "format")));
      c.offsets_format = *f;
    }
    for (const char* k : {"length", "beam", "draft", "depth", "a2", "alpha"})
      if (r.node(hull, k)) throw InputError(r.where(r.node(hull, k)), std::string("hull.") + k, "applies to a generator only");
  } else {
    if (r.node(hull, "format")) throw InputError(r.where(r.node(hull, "format")), "hull.format", "applies to hull.offsets only");
    c.generator = *generator;
    if (c.generator == "wigley") {
      c.wigley.length = r.number(hull, "hull", "length").value_or(c.wigley.length);
      c.wigley.beam = r.number(hull, "hull", "beam").value_or(c.wigley.beam);
      c.wigley.draft = r.number(hull, "hull", "draft").value_or(c.wigley.draft);
      c.wigley.depth = r.number(hull, "hull", "depth").value_or(0.0);
      c.wigley.a2 = r.number(hull, "hull", "a2").value_or(c.wigley.a2);
      c.wigley.alpha = r.number(hull, "hull", "alpha").value_or(c.wigley.alpha);
    } else if (c.generator == "barge") {
      c.barge.length = r.required_number(hull, "hull", "length");
      c.barge.beam = r.required_number(hull, "hull", "beam");
      c.barge.depth = r.required_number(hull, "hull", "depth");
      for (const char* k : {"draft", "a2", "alpha"})
        if (r.node(hull, k)) throw InputError(r.where(r.node(hull, k)), std::string("hull.") + k, "does not apply to a barge");
    } else {
      throw InputError(r.where(r.node(hull, "generator")), "hull.generator", "'" + c.generator + "' is not wigley or barge");
    }
  }
  if (const auto n = r.number(hull, "hull", "stations")) c.stations = to_count(*n, "hull.stations", r.where(r.node(hull, "stations")), 5);

  // [loading]
  const toml::table* loading = r.table("loading", true);
  r.only(*loading, "loading", {"draft", "displacement", "lcg", "trim_deg", "kg", "gyration"});
  c.draft = r.number(loading, "loading", "draft");
  c.displacement = r.number(loading, "loading", "displacement");
  c.lcg = r.number(loading, "loading", "lcg");
  if (c.draft.has_value() == c.displacement.has_value())
    throw InputError(r.where(loading), "loading", "give exactly one of loading.draft and loading.displacement (with lcg)");
  if (c.draft) core::check::positive(*c.draft, "loading.draft", r.where(r.node(loading, "draft")));
  if (c.displacement) {
    core::check::positive(*c.displacement, "loading.displacement", r.where(r.node(loading, "displacement")));
    if (!c.lcg) throw InputError(r.where(loading), "loading.lcg", "required with loading.displacement");
  }
  if (const auto trim = r.number(loading, "loading", "trim_deg")) {
    if (c.displacement) throw InputError(r.where(r.node(loading, "trim_deg")), "loading.trim_deg", "is solved from displacement and lcg");
    core::check::in_range(*trim, -20.0, 20.0, "loading.trim_deg", r.where(r.node(loading, "trim_deg")));
    c.trim = *trim * core::kPi / 180.0;
  }
  c.kg = r.required_number(loading, "loading", "kg");
  core::check::non_negative(c.kg, "loading.kg", r.where(r.node(loading, "kg")));
  const auto gyration = r.numbers(loading, "loading", "gyration");
  if (!gyration) throw InputError(r.where(loading), "loading.gyration", "required key is missing ([kxx, kyy, kzz] in m)");
  if (gyration->size() != 3) throw InputError(r.where(r.node(loading, "gyration")), "loading.gyration", "needs 3 values [kxx, kyy, kzz]");
  for (double v : *gyration) core::check::positive(v, "loading.gyration", r.where(r.node(loading, "gyration")));
  c.kxx = (*gyration)[0];
  c.kyy = (*gyration)[1];
  c.kzz = (*gyration)[2];

  // [fluid]
  const toml::table* fluid = r.table("fluid", false);
  if (fluid) r.only(*fluid, "fluid", {"rho", "g"});
  c.rho = r.number(fluid, "fluid", "rho").value_or(c.rho);
  c.g = r.number(fluid, "fluid", "g").value_or(c.g);
  core::check::in_range(c.rho, 500.0, 2000.0, "fluid.rho", r.where(r.node(fluid, "rho")));
  core::check::in_range(c.g, 1.0, 30.0, "fluid.g", r.where(r.node(fluid, "g")));

  // [conditions]
  const toml::table* cond = r.table("conditions", true);
  r.only(*cond, "conditions", {"speeds", "speeds_knots", "froude", "headings", "omega", "periods", "lambda_over_L", "wave_amplitude", "wave_slope"});
  const auto speeds = r.numbers(cond, "conditions", "speeds"), knots = r.numbers(cond, "conditions", "speeds_knots"),
             froude = r.numbers(cond, "conditions", "froude");
  if (speeds.has_value() + knots.has_value() + froude.has_value() != 1)
    throw InputError(r.where(cond), "conditions.speeds", "give exactly one of speeds (m/s), speeds_knots, froude");
  const double ref_length = c.generator == "wigley" ? c.wigley.length : c.generator == "barge" ? c.barge.length : 0.0;
  if (speeds) c.speeds = *speeds;
  if (knots)
    for (double v : *knots) c.speeds.push_back(v * 1852.0 / 3600.0);
  if (froude) {
    if (ref_length <= 0.0) throw InputError(r.where(r.node(cond, "froude")), "conditions.froude", "needs a generated hull's length; give speeds");
    for (double v : *froude) c.speeds.push_back(v * std::sqrt(c.g * ref_length));
  }
  for (double v : c.speeds) core::check::in_range(v, -100.0, 100.0, "conditions.speeds", r.where(cond));
  const auto headings = r.numbers(cond, "conditions", "headings");
  if (!headings) throw InputError(r.where(cond), "conditions.headings", "required key is missing (degrees, 180 = head seas)");
  bool all_small = true, any_fraction = false;
  for (double h : *headings) {
    core::check::in_range(h, -360.0, 360.0, "conditions.headings", r.where(r.node(cond, "headings")));
    all_small = all_small && std::abs(h) <= 2.0 * core::kPi + 1e-9;
    any_fraction = any_fraction || h != std::round(h);
    c.headings.push_back(h * core::kPi / 180.0);
  }
  if (all_small && any_fraction)
    throw InputError(r.where(r.node(cond, "headings")), "conditions.headings",
                     "values look like radians: headings are in degrees (180 = head seas)");
  const auto omega = r.numbers(cond, "conditions", "omega"), periods = r.numbers(cond, "conditions", "periods"),
             lambda = r.numbers(cond, "conditions", "lambda_over_L");
  if (omega.has_value() + periods.has_value() + lambda.has_value() != 1)
    throw InputError(r.where(cond), "conditions.omega", "give exactly one of omega (rad/s), periods (s), lambda_over_L");
  if (omega) c.omegas = *omega;
  if (periods)
    for (double t : *periods) {
      core::check::positive(t, "conditions.periods", r.where(r.node(cond, "periods")));
      c.omegas.push_back(2.0 * core::kPi / t);
    }
  if (lambda) {
    if (ref_length <= 0.0) throw InputError(r.where(r.node(cond, "lambda_over_L")), "conditions.lambda_over_L", "needs a generated hull's length");
    for (double l : *lambda) {
      core::check::positive(l, "conditions.lambda_over_L", r.where(r.node(cond, "lambda_over_L")));
      c.omegas.push_back(std::sqrt(c.g * 2.0 * core::kPi / (l * ref_length)));
    }
  }
  for (double w : c.omegas) core::check::positive(w, "conditions.omega", r.where(cond));
  std::sort(c.omegas.begin(), c.omegas.end());
  c.wave_amplitude = r.number(cond, "conditions", "wave_amplitude").value_or(1.0);
  core::check::positive(c.wave_amplitude, "conditions.wave_amplitude", r.where(r.node(cond, "wave_amplitude")));
  if (const auto slope = r.number(cond, "conditions", "wave_slope")) {
    if (r.node(cond, "wave_amplitude"))
      throw InputError(r.where(r.node(cond, "wave_slope")), "conditions.wave_slope", "give wave_amplitude or wave_slope, not both");
    core::check::in_range(*slope, 1e-6, 0.5, "conditions.wave_slope", r.where(r.node(cond, "wave_slope")));
    c.wave_slope = *slope;
  }

  // [sections], [strip], [damping], [output]
  const toml::table* sections = r.table("sections", false);
  if (sections) r.only(*sections, "sections", {"segments", "scheme"});
  if (const auto n = r.number(sections, "sections", "segments"))
    c.segments = to_count(*n, "sections.segments", r.where(r.node(sections, "segments")), 8);
  if (const auto s = r.text(sections, "sections", "scheme")) {
    if (*s != "default" && *s != "plain") throw InputError(r.where(r.node(sections, "scheme")), "sections.scheme", "must be default or plain");
    c.plain_scheme = *s == "plain";
  }
  const toml::table* st = r.table("strip", false);
  if (st) r.only(*st, "strip", {"transom_terms", "speed_terms", "frequencies"});
  c.transom_terms = r.boolean(st, "strip", "transom_terms").value_or(true);
  c.speed_terms = r.boolean(st, "strip", "speed_terms").value_or(true);
  if (const auto n = r.number(st, "strip", "frequencies"))
    c.frequencies = to_count(*n, "strip.frequencies", r.where(r.node(st, "frequencies")), 8);
  const toml::table* damping = r.table("damping", false);
  if (damping)
    r.only(*damping, "damping", {"roll_fraction_critical", "roll_linear", "roll_quadratic", "ikeda", "bilge_keel_breadth",
                                 "bilge_keel_x", "viscosity", "lift_kappa", "relaxation", "max_iterations", "tolerance"});
  auto at = [&](const char* key) { return r.where(damping ? r.node(damping, key) : nullptr); };
  c.roll_damping_fraction = r.number(damping, "damping", "roll_fraction_critical").value_or(0.0);
  core::check::in_range(c.roll_damping_fraction, 0.0, 1.0, "damping.roll_fraction_critical", at("roll_fraction_critical"));
  c.roll_linear = r.number(damping, "damping", "roll_linear").value_or(0.0);
  core::check::non_negative(c.roll_linear, "damping.roll_linear", at("roll_linear"));
  c.roll_quadratic = r.number(damping, "damping", "roll_quadratic").value_or(0.0);
  core::check::non_negative(c.roll_quadratic, "damping.roll_quadratic", at("roll_quadratic"));
  c.ikeda = r.boolean(damping, "damping", "ikeda").value_or(false);
  c.bilge_keel_breadth = r.number(damping, "damping", "bilge_keel_breadth").value_or(0.0);
  core::check::non_negative(c.bilge_keel_breadth, "damping.bilge_keel_breadth", at("bilge_keel_breadth"));
  if (const auto x = r.numbers(damping, "damping", "bilge_keel_x")) {
    if (x->size() != 2 || !((*x)[1] > (*x)[0]))
      throw InputError(at("bilge_keel_x"), "damping.bilge_keel_x", "must be [x_aft, x_fore] in m with x_fore > x_aft");
    c.bilge_keel_x_aft = (*x)[0];
    c.bilge_keel_x_fore = (*x)[1];
  }
  if ((c.bilge_keel_breadth > 0.0) != (c.bilge_keel_x_fore > c.bilge_keel_x_aft))
    throw InputError(at(c.bilge_keel_breadth > 0.0 ? "bilge_keel_breadth" : "bilge_keel_x"),
                     c.bilge_keel_breadth > 0.0 ? "damping.bilge_keel_x" : "damping.bilge_keel_breadth",
                     "bilge keels need both bilge_keel_breadth and bilge_keel_x");
  if (c.bilge_keel_breadth > 0.0 && !c.ikeda)
    throw InputError(at("bilge_keel_breadth"), "damping.bilge_keel_breadth", "bilge keels are modelled by Ikeda's method: set ikeda = true");
  c.viscosity = r.number(damping, "damping", "viscosity").value_or(c.viscosity);
  core::check::positive(c.viscosity, "damping.viscosity", at("viscosity"));
  if (const auto k = r.text(damping, "damping", "lift_kappa")) {
    if (*k != "ikeda" && *k != "seaway") throw InputError(at("lift_kappa"), "damping.lift_kappa", "must be ikeda or seaway");
    c.lift_kappa_seaway = *k == "seaway";
  }
  c.iteration_relaxation = r.number(damping, "damping", "relaxation").value_or(0.5);
  if (!(c.iteration_relaxation > 0.0 && c.iteration_relaxation <= 1.0))
    throw InputError(at("relaxation"), "damping.relaxation", "must lie in (0, 1]");
  if (const auto n = r.number(damping, "damping", "max_iterations")) c.iteration_max = to_count(*n, "damping.max_iterations", at("max_iterations"), 1);
  c.iteration_tolerance = r.number(damping, "damping", "tolerance").value_or(1e-3);
  core::check::in_range(c.iteration_tolerance, 1e-12, 0.5, "damping.tolerance", at("tolerance"));
  const toml::table* external = r.table("external", false);
  if (external) {
    r.only(*external, "external", {"damping", "stiffness"});
    for (const char* key : {"damping", "stiffness"}) {
      const toml::node* node = external->get(key);
      if (!node) continue;
      const std::string field = std::string("external.") + key;
      const toml::array* rows = node->as_array();
      if (!rows || rows->size() != 6) throw InputError(r.where(node), field, "must be a 6 x 6 array of arrays (modes surge..yaw)");
      auto& m = std::string(key) == "damping" ? c.external_damping : c.external_stiffness;
      for (std::size_t i = 0; i < 6; ++i) {
        const toml::array* row = (*rows)[i].as_array();
        if (!row || row->size() != 6) throw InputError(r.where(&(*rows)[i]), field, "row " + std::to_string(i + 1) + " must hold 6 numbers");
        for (std::size_t j = 0; j < 6; ++j) {
          const auto v = (*row)[j].value<double>();
          if (!v || (*row)[j].is_boolean()) throw InputError(r.where(&(*row)[j]), field, "entries must be numbers");
          core::check::finite(*v, field, r.where(&(*row)[j]));
          m[i][j] = *v;
        }
      }
    }
  }
  const toml::table* output = r.table("output", false);
  if (output) {
    r.only(*output, "output", {"formats", "points"});
    if (const toml::node* pts = output->get("points")) {
      const toml::array* a = pts->as_array();
      if (!a) throw InputError(r.where(pts), "output.points", "must be an array of [x, y, z] arrays (m)");
      for (const auto& item : *a) {
        const toml::array* p = item.as_array();
        if (!p || p->size() != 3) throw InputError(r.where(&item), "output.points", "each point is [x, y, z] in m");
        std::array<double, 3> xyz{};
        for (std::size_t k = 0; k < 3; ++k) {
          const auto v = (*p)[k].value<double>();
          if (!v || (*p)[k].is_boolean()) throw InputError(r.where(&item), "output.points", "coordinates must be numbers");
          core::check::finite(*v, "output.points", r.where(&item));
          xyz[k] = *v;
        }
        c.points.push_back(xyz);
      }
    }
    if (const toml::node* f = output->get("formats")) {
      const toml::array* a = f->as_array();
      if (!a) throw InputError(r.where(f), "output.formats", "must be an array of strings");
      c.formats.clear();
      for (const auto& item : *a) {
        const auto v = item.value<std::string>();
        if (!v || (*v != "csv" && *v != "json" && *v != "wamit"))
          throw InputError(r.where(&item), "output.formats", "entries are csv, json or wamit");
        c.formats.push_back(*v);
      }
    }
  }
  c.foils = parse_foil_case(root, path);
  return c;
}

}  // namespace seakeep::cli
