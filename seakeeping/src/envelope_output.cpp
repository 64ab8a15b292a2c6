// The envelope's text outputs (docs/envelope.md "Outputs"): envelope.csv, summary.json and the
// time histories of a run.
#include <cmath>
#include <map>

#include "json_number.hpp"
#include "seakeep/core/constants.hpp"
#include "seakeep/core/number_format.hpp"
#include "seakeep/seakeeping/envelope.hpp"

namespace seakeep::seakeeping {

namespace {

using core::csv_number;
using nlohmann::ordered_json;

constexpr double kDeg = 180.0 / core::kPi;

// CSV cell: empty for NaN, inf / -inf spelt out.
std::string cell(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return csv_number(v);
}

// Column of a criterion's measure in envelope.csv, and the factor from SI to that column's unit.
std::pair<std::string, double> measure_column(EnvelopeQuantity q) {
  switch (q) {
    case EnvelopeQuantity::Heave: return {"heave_max_m", 1.0};
    case EnvelopeQuantity::Pitch: return {"pitch_max_deg", kDeg};
    case EnvelopeQuantity::Roll: return {"roll_max_deg", kDeg};
    case EnvelopeQuantity::VerticalAcceleration: return {"vertical_acceleration_max_g", 1.0};
    case EnvelopeQuantity::CushionCollapse: return {"cushion_pressure_min_pa", 1.0};
    case EnvelopeQuantity::WetDeckImpact: return {"wet_deck_clearance_min_m", 1.0};
    case EnvelopeQuantity::SealLiftOff: return {"seal_lift_off_max", 1.0};
  }
  return {"?", 1.0};
}

ordered_json limit_json(const std::optional<double>& v, double factor) {
  return v ? json_number(*v * factor) : ordered_json(nullptr);
}

ordered_json point_json(const EnvelopePoint& p) {
  ordered_json j;
  j["yield_kt"] = json_number(p.yield_kt);
  j["range_m"] = json_number(p.range);
  j["heading_deg"] = json_number(p.heading * kDeg);
  j["speed_m_s"] = json_number(p.speed);
  return j;
}

ordered_json numbers(const std::vector<double>& v, double factor = 1.0) {
  ordered_json a = ordered_json::array();
  for (double x : v) a.push_back(json_number(x * factor));
  return a;
}

}  // namespace

std::string envelope_csv(const EnvelopeResult& r) {
  std::string out = "# seakeep envelope: " + r.criteria.title +
                    "; heading in deg (180 = head seas); maxima of |x| (minima for cushion pressure and wet-deck clearance);"
                    " utilisation = fraction of the level's limits used\n"
                    "yield_kt,range_m,heading_deg,speed_m_s,start_s,duration_s";
  for (EnvelopeQuantity q : kAllEnvelopeQuantities) out += "," + measure_column(q).first;
  out += ",survival_utilisation,operability_utilisation,verdict,deciding_criterion,decided_at_s\n";
  for (const EnvelopeRun& run : r.runs) {
    const RunAssessment& a = run.assessment;
    out += csv_number(run.point.yield_kt) + "," + csv_number(run.point.range) + "," + csv_number(run.point.heading * kDeg) + "," +
           csv_number(run.point.speed) + "," + csv_number(run.start) + "," + csv_number(run.duration);
    for (EnvelopeQuantity q : kAllEnvelopeQuantities) out += "," + cell(a.measures[static_cast<std::size_t>(q)] * measure_column(q).second);
    out += "," + cell(a.survival_utilisation) + "," + cell(a.operability_utilisation) + "," + to_string(a.verdict) + "," +
           (a.deciding ? to_string(*a.deciding) : "") + "," + cell(a.decided_at) + "\n";
  }
  return out;
}

std::string simulation_csv(const SimulationResult& r) {
  std::string out;
  for (std::size_t i = 0; i < r.columns.size(); ++i) out += (i ? "," : "") + r.columns[i];
  out += "\n";
  for (const auto& row : r.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + cell(row[i]);
    out += "\n";
  }
  return out;
}

std::string envelope_summary_json(const EnvelopeResult& r, const std::string& case_name) {
  ordered_json j;
  j["case"] = case_name;
  j["criteria_title"] = r.criteria.title;
  ordered_json criteria = ordered_json::array();
  for (EnvelopeQuantity q : kAllEnvelopeQuantities) {
    const EnvelopeCriterion& c = r.criteria[q];
    const auto [column, factor] = measure_column(q);
    ordered_json e;
    e["name"] = to_string(q);
    e["column"] = column;
    e["operability"] = limit_json(c.operability, factor);
    e["survival"] = limit_json(c.survival, factor);
    e["exceeded_when"] = q == EnvelopeQuantity::CushionCollapse ? "<= limit" : q == EnvelopeQuantity::WetDeckImpact ? "< limit" : "> limit";
    e["source"] = c.source;
    criteria.push_back(e);
  }
  j["criteria"] = criteria;
  const EnvelopeStudy& s = r.study;
  ordered_json m;
  m["yields_kt"] = numbers(s.yields_kt);
  m["ranges_m"] = numbers(s.ranges);
  m["headings_deg"] = numbers(s.headings, kDeg);
  m["speeds_m_s"] = numbers(s.speeds);
  m["depth_m"] = json_number(s.depth);  // null: deep water
  m["burst_depth_m"] = s.burst_depth ? json_number(*s.burst_depth) : ordered_json(nullptr);
  m["dt_s"] = json_number(s.dt);
  m["duration_s"] = s.duration ? json_number(*s.duration) : ordered_json("per run (explosion_timing)");
  m["runs"] = r.runs.size();
  j["matrix"] = m;
  std::map<std::string, int> counts{{"safe", 0}, {"operability_exceeded", 0}, {"survival_exceeded", 0}};
  std::map<std::string, int> warnings;
  for (const EnvelopeRun& run : r.runs) {
    ++counts[to_string(run.assessment.verdict)];
    for (const auto& w : run.warnings) ++warnings[w];
    for (const auto& w : run.assessment.warnings) ++warnings[w];
  }
  j["verdicts"] = {{"safe", counts["safe"]},
                   {"operability_exceeded", counts["operability_exceeded"]},
                   {"survival_exceeded", counts["survival_exceeded"]}};
  ordered_json per_yield = ordered_json::array();
  for (std::size_t y = 0; y < s.yields_kt.size(); ++y) {
    const EnvelopeRun& w = r.runs[r.worst[y]];
    ordered_json e;
    e["yield_kt"] = json_number(s.yields_kt[y]);
    ordered_json worst = point_json(w.point);
    worst["verdict"] = to_string(w.assessment.verdict);
    worst["deciding_criterion"] = w.assessment.deciding ? ordered_json(to_string(*w.assessment.deciding)) : ordered_json(nullptr);
    worst["decided_at_s"] = json_number(w.assessment.decided_at);
    worst["time_histories"] = "worst_" + csv_number(s.yields_kt[y]) + "kt.csv";
    e["worst_run"] = worst;
    ordered_json safe = ordered_json::array();
    for (const SafeStandOff& so : r.safe_stand_offs)
      if (so.yield_kt == s.yields_kt[y]) {
        ordered_json k;
        k["heading_deg"] = json_number(so.heading * kDeg);
        k["speed_m_s"] = json_number(so.speed);
        k["survival_m"] = json_number(so.survival);  // null: not safe at the largest stand-off
        k["operability_m"] = json_number(so.operability);
        safe.push_back(k);
      }
    e["safe_stand_off"] = safe;
    const EnvelopeRun& first = r.runs[y * (r.runs.size() / s.yields_kt.size())];
    e["maximum_wave_height_m_at_first_range"] = json_number(first.timing.wave.height);
    e["maximum_wave_period_s"] = json_number(first.timing.wave.period);
    per_yield.push_back(e);
  }
  j["yields"] = per_yield;
  ordered_json wl = ordered_json::array();
  for (const auto& [text, n] : warnings) wl.push_back({{"warning", text}, {"runs", n}});
  j["warnings"] = wl;
  return json_text(j);
}

}  // namespace seakeep::seakeeping
