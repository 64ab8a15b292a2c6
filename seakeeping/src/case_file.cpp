#include "seakeep/seakeeping/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "cushion_case_toml.hpp"
#include "foil_case_toml.hpp"
#include "mass_distribution_toml.hpp"
#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/text_file.hpp"
#include "seakeep/core/validate.hpp"
#include "seakeep/hullgen/offsets_io.hpp"
#include "seakeep/seakeeping/output_formats.hpp"
#include "seakeep/strip/added_resistance.hpp"
#include "seakeep/strip/frank.hpp"
#include "toml_keys.hpp"

namespace seakeep::seakeeping {

using core::InputError;

namespace {

constexpr double kMaxWavelength = 1e5;      // m, deep-water waves (read_conditions)
constexpr double kMaxWaveAmplitude = 100.0; // m, linear waves (read_conditions)

// [hull]; returns the generated hull's length (0 for files), which froude and lambda_over_L need.
double read_hull(const TomlKeys& k, const std::filesystem::path& folder, HullSpec& h) {
  k.only({"offsets", "mesh", "up", "units", "format", "generator", "stations", "length", "beam", "draft", "depth", "a2", "alpha"});
  const auto offsets = k.text("offsets");
  const auto generator = k.text("generator");
  const auto mesh = k.text("mesh");
  if (offsets.has_value() + generator.has_value() + mesh.has_value() != 1)
    throw InputError(k.where(), "hull", "give exactly one of hull.offsets, hull.mesh and hull.generator");
  if (mesh) {
    hullgen::HullSource s;
    s.path = (folder / *mesh).string();
    const std::string up = k.text("up").value_or("auto");
    if (up != "auto" && up != "z" && up != "y") throw InputError(k.where("up"), "hull.up", "'" + up + "' is not auto, z or y");
    s.up = hullgen::up_axis(up, k.where("up"));
    h.file = s;
  } else if (k.node("up")) {
    throw InputError(k.where("up"), "hull.up", "applies to a mesh only");
  }
  if (offsets || mesh) {
    if (offsets) {
      h.file = hullgen::HullSource{};
      h.file->path = (folder / *offsets).string();
    }
    h.where = k.where(offsets ? "offsets" : "mesh");
    // Named at the case's key, before the reader's own check names only the path (issue 21).
    std::error_code ec;
    const auto type = std::filesystem::status(h.file->path, ec).type();
    if (type == std::filesystem::file_type::directory)
      throw InputError(h.where, offsets ? "hull.offsets" : "hull.mesh", "'" + h.file->path + "' is a directory, not a file");
    if (!ec && type != std::filesystem::file_type::not_found && type != std::filesystem::file_type::regular)
      throw InputError(h.where, offsets ? "hull.offsets" : "hull.mesh",
                       "'" + h.file->path + "' is not a regular file (a device, FIFO or socket cannot be read as an input)");
    double scale = 1.0;
    try {
      scale = hullgen::length_unit_scale(k.text("units").value_or("m"));
    } catch (const InputError&) {  // the unit parser names the command-line option
      throw InputError(k.where("units"), "hull.units", "unknown length unit '" + k.text("units").value_or("") + "' (m, mm, cm, ft, in)");
    }
    // A mesh is always scaled (default metres); offsets only when units are given (a native file
    // may state its own).
    if (mesh || k.node("units")) h.file->unit_scale = scale;
    if (const auto f = k.text("format")) {
      if (mesh) throw InputError(k.where("format"), "hull.format", "applies to hull.offsets only");
      if (*f != "auto" && *f != "csv" && *f != "offsets" && *f != "pdstrip")
        throw InputError(k.where("format"), "hull.format", "unknown offsets format '" + *f + "' (auto, csv, offsets, pdstrip)");
      h.file->format = hullgen::offsets_format(*f);
    }
    for (const char* key : {"length", "beam", "draft", "depth", "a2", "alpha"})
      if (k.node(key)) throw InputError(k.where(key), std::string("hull.") + key, "applies to a generator only");
  } else {
    if (k.node("format")) throw InputError(k.where("format"), "hull.format", "applies to hull.offsets only");
    h.generator = *generator;
    if (h.generator == "wigley") {
      h.wigley.length = k.number("length").value_or(h.wigley.length);
      h.wigley.beam = k.number("beam").value_or(h.wigley.beam);
      h.wigley.draft = k.number("draft").value_or(h.wigley.draft);
      h.wigley.depth = k.number("depth").value_or(0.0);
      h.wigley.a2 = k.number("a2").value_or(h.wigley.a2);
      h.wigley.alpha = k.number("alpha").value_or(h.wigley.alpha);
      // checked here, so that a zero length is not first met by froude or lambda_over_L
      for (const auto& [key, v] : {std::pair{"length", h.wigley.length}, {"beam", h.wigley.beam}, {"draft", h.wigley.draft}})
        if (k.node(key)) core::check::positive(v, std::string("hull.") + key, k.where(key));
    } else if (h.generator == "barge") {
      h.barge.length = k.required("length");
      h.barge.beam = k.required("beam");
      h.barge.depth = k.required("depth");
      for (const auto& [key, v] : {std::pair{"length", h.barge.length}, {"beam", h.barge.beam}, {"depth", h.barge.depth}})
        core::check::positive(v, std::string("hull.") + key, k.where(key));
      for (const char* key : {"draft", "a2", "alpha"})
        if (k.node(key)) throw InputError(k.where(key), std::string("hull.") + key, "does not apply to a barge");
    } else {
      throw InputError(k.where("generator"), "hull.generator", "'" + h.generator + "' is not wigley or barge");
    }
  }
  h.stations = k.count("stations", 5).value_or(0);
  return h.generator == "wigley" ? h.wigley.length : h.generator == "barge" ? h.barge.length : 0.0;
}

// Loading lengths larger than this many hull lengths are refused as physically absurd: G lies
// within the hull (kg below the deck) and a radius of gyration is about 0.3-0.4 B for roll and
// 0.25 L for pitch and yaw (Faltinsen 1990, ch. 3); 100 L leaves room for any real distribution
// while keeping the mass matrix and the restoring terms far from overflow.
constexpr double kMaxLoadingLengths = 100.0;

void check_loading_scale(double value, double ref_length, const char* field, const std::string& where) {
  if (ref_length > 0.0 && std::abs(value) > kMaxLoadingLengths * ref_length)
    throw InputError(where, field, "is " + core::check::number(value) + " m, more than " + core::check::number(kMaxLoadingLengths) +
                                       " hull lengths (" + core::check::number(ref_length) + " m): not a physical loading");
}

void read_loading(const TomlKeys& k, const std::filesystem::path& folder, double ref_length, RaoCase& c) {
  k.only({"draft", "displacement", "lcg", "trim_deg", "kg", "gyration", "mass_distribution", "mass"});
  c.mass_distribution = read_mass_distribution(k, folder);
  c.draft = k.number("draft");
  c.displacement = k.number("displacement");
  c.lcg = k.number("lcg");
  if (c.cushion) {
    // A cushion craft: the sidehulls' draft at the reference point (the cushion carries the
    // rest of cushion.mass), or nothing for a craft with no hull in the water.
    if (c.displacement) throw InputError(k.where("displacement"), "loading.displacement", "a cushion craft's mass is cushion.mass");
    if (c.has_hull() && !c.draft) throw InputError(k.where(), "loading.draft", "required for the sidehulls of a cushion craft (m above the baseline)");
    if (!c.has_hull() && c.draft) throw InputError(k.where("draft"), "loading.draft", "applies to a craft with sidehulls ([hull])");
    if (c.has_hull() && !c.lcg) throw InputError(k.where(), "loading.lcg", "required for a cushion craft (x of G in hull axes)");
  } else if (c.draft.has_value() == c.displacement.has_value() && !(c.mass_distribution && !c.draft)) {
    throw InputError(k.where(), "loading", "give exactly one of loading.draft and loading.displacement (with lcg)");
  }
  if (c.draft) core::check::positive(*c.draft, "loading.draft", k.where("draft"));
  if (c.displacement) {
    core::check::positive(*c.displacement, "loading.displacement", k.where("displacement"));
    if (!c.lcg && !c.mass_distribution) throw InputError(k.where(), "loading.lcg", "required with loading.displacement");
  }
  if (const auto trim = k.number("trim_deg")) {
    if (c.displacement) throw InputError(k.where("trim_deg"), "loading.trim_deg", "is solved from displacement and lcg");
    core::check::in_range(*trim, -20.0, 20.0, "loading.trim_deg", k.where("trim_deg"));
    c.trim = *trim * core::kPi / 180.0;
  }
  if (c.mass_distribution) return apply_mass_distribution(k, c);  // kg, gyration, lcg from the items
  c.kg = k.required("kg");
  core::check::non_negative(c.kg, "loading.kg", k.where("kg"));
  check_loading_scale(c.kg, ref_length, "loading.kg", k.where("kg"));
  const auto gyration = k.numbers("gyration");
  if (!gyration) throw InputError(k.where(), "loading.gyration", "required key is missing ([kxx, kyy, kzz] in m)");
  if (gyration->size() != 3) throw InputError(k.where("gyration"), "loading.gyration", "needs 3 values [kxx, kyy, kzz]");
  for (double v : *gyration) {
    core::check::positive(v, "loading.gyration", k.where("gyration"));
    check_loading_scale(v, ref_length, "loading.gyration", k.where("gyration"));
  }
  c.kxx = (*gyration)[0];
  c.kyy = (*gyration)[1];
  c.kzz = (*gyration)[2];
}

void read_fluid(const TomlKeys& k, core::Fluid& f) {
  k.only({"rho", "g"});
  f.rho = k.number("rho").value_or(f.rho);
  f.g = k.number("g").value_or(f.g);
  core::check::in_range(f.rho, 500.0, 2000.0, "fluid.rho", k.where("rho"));
  core::check::in_range(f.g, 1.0, 30.0, "fluid.g", k.where("g"));
}

void read_conditions(const TomlKeys& k, double ref_length, RaoCase& c) {
  k.only({"speeds", "speeds_knots", "froude", "headings", "omega", "periods", "lambda_over_L", "wave_amplitude", "wave_slope"});
  const double g = c.fluid.g;
  const auto speeds = k.numbers("speeds"), knots = k.numbers("speeds_knots"), froude = k.numbers("froude");
  if (speeds.has_value() + knots.has_value() + froude.has_value() != 1)
    throw InputError(k.where(), "conditions.speeds", "give exactly one of speeds (m/s), speeds_knots, froude");
  if (speeds) c.speeds = *speeds;
  if (knots)
    for (double v : *knots) c.speeds.push_back(v * 1852.0 / 3600.0);
  if (froude) {
    if (ref_length <= 0.0) throw InputError(k.where("froude"), "conditions.froude", "needs a generated hull's length; give speeds");
    for (double v : *froude) c.speeds.push_back(v * std::sqrt(g * ref_length));
  }
  for (double v : c.speeds) core::check::in_range(v, -100.0, 100.0, "conditions.speeds", k.where());
  const auto headings = k.numbers("headings");
  if (!headings) throw InputError(k.where(), "conditions.headings", "required key is missing (degrees, 180 = head seas)");
  bool all_small = true, any_fraction = false;
  for (double h : *headings) {
    core::check::in_range(h, -360.0, 360.0, "conditions.headings", k.where("headings"));
    all_small = all_small && std::abs(h) <= 2.0 * core::kPi + 1e-9;
    any_fraction = any_fraction || h != std::round(h);
    c.headings.push_back(h * core::kPi / 180.0);
  }
  if (all_small && any_fraction)
    throw InputError(k.where("headings"), "conditions.headings", "values look like radians: headings are in degrees (180 = head seas)");
  const auto omega = k.numbers("omega"), periods = k.numbers("periods"), lambda = k.numbers("lambda_over_L");
  if (omega.has_value() + periods.has_value() + lambda.has_value() != 1)
    throw InputError(k.where(), "conditions.omega", "give exactly one of omega (rad/s), periods (s), lambda_over_L");
  if (omega) c.omegas = *omega;
  if (periods)
    for (double t : *periods) {
      core::check::positive(t, "conditions.periods", k.where("periods"));
      c.omegas.push_back(2.0 * core::kPi / t);
    }
  if (lambda) {
    if (ref_length <= 0.0) throw InputError(k.where("lambda_over_L"), "conditions.lambda_over_L", "needs a generated hull's length");
    for (double l : *lambda) {
      core::check::positive(l, "conditions.lambda_over_L", k.where("lambda_over_L"));
      c.omegas.push_back(std::sqrt(g * 2.0 * core::kPi / (l * ref_length)));
    }
  }
  const char* frequency_key = omega ? "omega" : periods ? "periods" : "lambda_over_L";
  c.frequency_key = frequency_key;
  c.frequency_where = k.where(frequency_key);
  for (double w : c.omegas) {
    core::check::positive(w, "conditions.omega", k.where());
    // Deep-water waves (omega^2 = g k) need a depth above half the wavelength; no ocean is deeper
    // than 11 km, so waves longer than kMaxWavelength are outside the theory (and far longer
    // ones underflow omega^2).
    const double wavelength = 2.0 * core::kPi * g / (w * w);
    if (!(wavelength <= kMaxWavelength))
      throw InputError(k.where(frequency_key), std::string("conditions.") + frequency_key,
                       "gives omega = " + core::check::number(w) + " rad/s, a deep-water wavelength of " + core::check::number(wavelength) +
                           " m: strip theory's deep-water waves are limited to " + core::check::number(kMaxWavelength) +
                           " m (period " + core::check::number(std::sqrt(2.0 * core::kPi * kMaxWavelength / g)) + " s)");
  }
  std::sort(c.omegas.begin(), c.omegas.end());
  c.wave_amplitude = k.number("wave_amplitude").value_or(1.0);
  core::check::positive(c.wave_amplitude, "conditions.wave_amplitude", k.where("wave_amplitude"));
  // The amplitude feeds the amplitude-dependent terms (viscous roll damping, foils): a linear
  // wave of more than kMaxWaveAmplitude (over three times the highest wave recorded at sea,
  // about 30 m crest to trough) is outside the theory.
  if (c.wave_amplitude > kMaxWaveAmplitude)
    throw InputError(k.where("wave_amplitude"), "conditions.wave_amplitude",
                     "is " + core::check::number(c.wave_amplitude) + " m, above the limit of linear waves, " +
                         core::check::number(kMaxWaveAmplitude) + " m");
  if (const auto slope = k.number("wave_slope")) {
    if (k.node("wave_amplitude"))
      throw InputError(k.where("wave_slope"), "conditions.wave_slope", "give wave_amplitude or wave_slope, not both");
    core::check::in_range(*slope, 1e-6, 0.5, "conditions.wave_slope", k.where("wave_slope"));
    c.wave_slope = *slope;
  }
}

void read_numerics(const TomlKeys& sections, const TomlKeys& st, RaoCase& c) {
  sections.only({"segments", "scheme"});
  c.segments = sections.count("segments", 8).value_or(c.segments);
  if (c.segments > strip::kMaxSegments)
    throw InputError(sections.where("segments"), "sections.segments",
                     "is " + std::to_string(c.segments) + ", above the limit of " + std::to_string(strip::kMaxSegments) +
                         " segments per half section (the close-fit solve is dense, O(N^3) per frequency)");
  if (const auto s = sections.text("scheme")) {
    if (*s != "default" && *s != "plain") throw InputError(sections.where("scheme"), "sections.scheme", "must be default or plain");
    c.plain_scheme = *s == "plain";
  }
  st.only({"transom_terms", "speed_terms", "frequencies"});
  c.transom_terms = st.flag("transom_terms").value_or(true);
  c.speed_terms = st.flag("speed_terms").value_or(true);
  c.frequencies = st.count("frequencies", 8).value_or(c.frequencies);
}

void read_damping(const TomlKeys& k, RaoCase& c) {
  k.only({"roll_fraction_critical", "roll_linear", "roll_quadratic", "ikeda", "bilge_keel_breadth", "bilge_keel_x", "viscosity",
          "lift_kappa", "relaxation", "max_iterations", "tolerance"});
  auto at = [&](const char* key) { return k.where(key); };
  c.roll_damping_fraction = k.number("roll_fraction_critical").value_or(0.0);
  core::check::in_range(c.roll_damping_fraction, 0.0, 1.0, "damping.roll_fraction_critical", at("roll_fraction_critical"));
  c.roll_linear = k.number("roll_linear").value_or(0.0);
  core::check::non_negative(c.roll_linear, "damping.roll_linear", at("roll_linear"));
  c.roll_quadratic = k.number("roll_quadratic").value_or(0.0);
  core::check::non_negative(c.roll_quadratic, "damping.roll_quadratic", at("roll_quadratic"));
  c.ikeda = k.flag("ikeda").value_or(false);
  c.bilge_keel_breadth = k.number("bilge_keel_breadth").value_or(0.0);
  core::check::non_negative(c.bilge_keel_breadth, "damping.bilge_keel_breadth", at("bilge_keel_breadth"));
  if (const auto x = k.numbers("bilge_keel_x")) {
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
  c.viscosity = k.number("viscosity").value_or(c.viscosity);
  core::check::positive(c.viscosity, "damping.viscosity", at("viscosity"));
  if (const auto kappa = k.text("lift_kappa")) {
    if (*kappa != "ikeda" && *kappa != "seaway") throw InputError(at("lift_kappa"), "damping.lift_kappa", "must be ikeda or seaway");
    c.lift_kappa_seaway = *kappa == "seaway";
  }
  c.iteration_relaxation = k.number("relaxation").value_or(0.5);
  if (!(c.iteration_relaxation > 0.0 && c.iteration_relaxation <= 1.0))
    throw InputError(at("relaxation"), "damping.relaxation", "must lie in (0, 1]");
  c.iteration_max = k.count("max_iterations", 1).value_or(c.iteration_max);
  c.iteration_tolerance = k.number("tolerance").value_or(1e-3);
  core::check::in_range(c.iteration_tolerance, 1e-12, 0.5, "damping.tolerance", at("tolerance"));
}

void read_external(const TomlKeys& k, RaoCase& c) {
  k.only({"damping", "stiffness"});
  for (const char* key : {"damping", "stiffness"}) {
    const toml::node* node = k.node(key);
    if (!node) continue;
    const std::string field = std::string("external.") + key;
    const toml::array* rows = node->as_array();
    if (!rows || rows->size() != 6) throw InputError(k.where(node), field, "must be a 6 x 6 array of arrays (modes surge..yaw)");
    auto& m = std::string(key) == "damping" ? c.external_damping : c.external_stiffness;
    for (std::size_t i = 0; i < 6; ++i) {
      const toml::array* row = (*rows)[i].as_array();
      if (!row || row->size() != 6) throw InputError(k.where(&(*rows)[i]), field, "row " + std::to_string(i + 1) + " must hold 6 numbers");
      for (std::size_t j = 0; j < 6; ++j) {
        const auto v = (*row)[j].value<double>();
        if (!v || (*row)[j].is_boolean()) throw InputError(k.where(&(*row)[j]), field, "entries must be numbers");
        core::check::finite(*v, field, k.where(&(*row)[j]));
        m[i][j] = *v;
      }
    }
  }
}

void read_output(const TomlKeys& k, RaoCase& c) {
  k.only({"formats", "points", "added_resistance", "loads", "loads_axis_z", "point_thresholds"});
  c.loads = read_loads_request(k);
  if (const toml::node* pts = k.node("points")) {
    const toml::array* a = pts->as_array();
    if (!a) throw InputError(k.where(pts), "output.points", "must be an array of [x, y, z] arrays (m)");
    for (const auto& item : *a) {
      const toml::array* p = item.as_array();
      if (!p || p->size() != 3) throw InputError(k.where(&item), "output.points", "each point is [x, y, z] in m");
      std::array<double, 3> xyz{};
      for (std::size_t i = 0; i < 3; ++i) {
        const auto v = (*p)[i].value<double>();
        if (!v || (*p)[i].is_boolean()) throw InputError(k.where(&item), "output.points", "coordinates must be numbers");
        core::check::finite(*v, "output.points", k.where(&item));
        xyz[i] = *v;
      }
      c.points.push_back(xyz);
    }
  }
  if (const toml::node* f = k.node("formats")) {
    const toml::array* a = f->as_array();
    if (!a) throw InputError(k.where(f), "output.formats", "must be an array of strings");
    c.formats.clear();
    for (const auto& item : *a) {
      const auto v = item.value<std::string>();
      if (!v || !is_output_format(*v)) throw InputError(k.where(&item), "output.formats", "entries are " + output_format_names());
      c.formats.push_back(*v);
    }
  }
  if (const toml::node* m = k.node("added_resistance")) {
    const auto v = m->value<std::string>();
    strip::AddedResistanceMethod method;
    if (!v || !strip::parse_method(*v, method))
      throw InputError(k.where(m), "output.added_resistance", "is \"combined\", \"gerritsma_beukelman\" or \"reflection\"");
    c.added_resistance_method = *v;
  }
}

// [output] point_thresholds = [{point = P, freeboard = F, keel_submergence = T, slam_velocity = V}, ...]
// (after the points): P a 1-based index of [output] points, at least one of F > 0 and T > 0 [m],
// V >= 0 [m/s] with T only. Every refusal names file:line and output.point_thresholds[i].key.
void read_point_thresholds(const TomlKeys& k, RaoCase& c) {
  const toml::node* n = k.node("point_thresholds");
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a) throw InputError(k.where(n), "output.point_thresholds", "must be an array of tables {point = P, freeboard = F, ...}");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string name = "output.point_thresholds[" + std::to_string(i + 1) + "]";
    const toml::table* t = (*a)[i].as_table();
    if (!t) throw InputError(k.where(&(*a)[i]), name, "must be a table {point = P, freeboard = F, keel_submergence = T}");
    const TomlKeys e(k.path(), t, name);
    e.only({"point", "freeboard", "keel_submergence", "slam_velocity"});
    RaoCase::PointThresholds p;
    const auto point = e.count("point", 1);
    if (!point) throw InputError(e.where(), e.field("point"), "is required (a 1-based index of output.points)");
    if (*point > static_cast<int>(c.points.size()))
      throw InputError(e.where("point"), e.field("point"), "is " + std::to_string(*point) + " but output.points holds " +
                                                               std::to_string(c.points.size()) + " point(s)");
    for (const auto& q : c.point_thresholds)
      if (q.point == *point) throw InputError(e.where("point"), e.field("point"), "repeats point " + std::to_string(*point));
    p.point = *point;
    p.freeboard = e.number("freeboard");
    p.keel_submergence = e.number("keel_submergence");
    p.slam_velocity = e.number("slam_velocity");
    if (p.freeboard) core::check::positive(*p.freeboard, e.field("freeboard"), e.where("freeboard"));
    if (p.keel_submergence) core::check::positive(*p.keel_submergence, e.field("keel_submergence"), e.where("keel_submergence"));
    if (p.slam_velocity) {
      if (!p.keel_submergence) throw InputError(e.where("slam_velocity"), e.field("slam_velocity"), "needs keel_submergence");
      core::check::non_negative(*p.slam_velocity, e.field("slam_velocity"), e.where("slam_velocity"));
    }
    if (!p.freeboard && !p.keel_submergence)
      throw InputError(e.where(), name, "gives neither freeboard nor keel_submergence");
    c.point_thresholds.push_back(p);
  }
}

}  // namespace

RaoCase read_case_file(const std::string& path) {
  core::check_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file for reading");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_case_text(text, path);
}

RaoCase parse_case_text(const std::string& text, const std::string& path) {
  const toml::table root = parse_toml(text, path);
  TomlKeys(path, &root, "").only({"hull", "loading", "conditions", "fluid", "sections", "strip", "damping", "external", "output", "foils", "cushion"});
  RaoCase c;
  c.path = path;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  c.cushion = parse_cushion_case(root, path);
  // An air-cushion craft may have no hull in the water (an ACV on its skirts).
  const TomlKeys hull = TomlKeys::sub(path, root, "hull", !c.cushion);
  const double ref_length = hull.present() ? read_hull(hull, folder, c.hull) : 0.0;
  read_loading(TomlKeys::sub(path, root, "loading", true), folder, ref_length, c);
  read_fluid(TomlKeys::sub(path, root, "fluid", false), c.fluid);
  read_conditions(TomlKeys::sub(path, root, "conditions", true), ref_length, c);
  read_numerics(TomlKeys::sub(path, root, "sections", false), TomlKeys::sub(path, root, "strip", false), c);
  read_damping(TomlKeys::sub(path, root, "damping", false), c);
  read_external(TomlKeys::sub(path, root, "external", false), c);
  read_output(TomlKeys::sub(path, root, "output", false), c);
  read_point_thresholds(TomlKeys::sub(path, root, "output", false), c);
  c.foils = parse_foil_case(root, path);
  return c;
}

}  // namespace seakeep::seakeeping
