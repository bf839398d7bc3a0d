#include "occusim/output/summary.hpp"

#include "occusim/io/files.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace occusim::output {

nlohmann::json summary_json(const model::Model& m, const sim::Result& r, const RunInfo& info) {
  nlohmann::json j;
  j["occusim_version"] = OCCUSIM_VERSION;
  j["scenario"] = info.scenario_file;
  j["title"] = m.title;
  j["complete"] = r.completed();
  j["outcome"] = sim::to_string(r.outcome);
  if (!r.completed()) j["message"] = r.message;
  j["warnings"] = r.warnings;
  j["time"] = {{"duration_s", info.duration}, {"reached_s", r.t_end}};
  j["integration"] = {{"steps", r.steps}, {"rejected", r.rejected}, {"evaluations", r.evaluations}};
  j["wall_time_s"] = info.wall_time_s;
  j["model"] = {{"segments", m.segments.size()}, {"generalized_speeds", m.nv}, {"total_mass_kg", m.total_mass()}};
  j["output"] = {{"csv", info.csv_file}, {"rows", info.rows}, {"columns", info.columns},
                 {"rate_hz", info.output_rate}};
  return j;
}

namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
template <class T>
nlohmann::json optional_json(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

nlohmann::json criterion_json(const injury::Criterion& c) {
  nlohmann::json j = {{"name", c.name},
                      {"value", number_or_null(c.value)},
                      {"unit", c.unit},
                      {"limit", optional_json(c.limit)},
                      {"pass", optional_json(c.pass)},
                      {"channel", c.channel},
                      {"t_start", optional_json(c.t_start)},
                      {"t_end", optional_json(c.t_end)},
                      {"source", c.source}};
  if (!c.error.empty()) j["error"] = c.error;
  return j;
}

}  // namespace

nlohmann::json injury_json(const injury::Evaluation& e) {
  nlohmann::json criteria = nlohmann::json::array(), peaks = nlohmann::json::array();
  for (const auto& c : e.criteria) criteria.push_back(criterion_json(c));
  for (const auto& p : e.peaks)
    peaks.push_back({{"channel", p.channel}, {"unit", p.unit}, {"peak", p.peak}, {"time", p.time}});
  return {{"injury", {{"criteria", criteria}, {"filtered", e.filtered}}}, {"peaks", peaks}};
}

void add_injury(nlohmann::json& summary, const injury::Evaluation& e) {
  const nlohmann::json j = injury_json(e);
  summary["injury"] = j["injury"];
  summary["peaks"] = j["peaks"];
}

std::string injury_table(const injury::Evaluation& e) {
  if (e.criteria.empty())
    return "injury criteria: none (the model has no head, chest, upper neck or femur; docs/injury.md)\n";
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-17s %11s %9s  %-5s %-17s %s\n", "criterion", "value", "limit", "pass",
                "time [ms]", "source");
  out += line;
  for (const auto& c : e.criteria) {
    char value[32] = "-", limit[32] = "-", when[48] = "";
    if (std::isfinite(c.value)) std::snprintf(value, sizeof value, "%.5g %s", c.value, c.unit.c_str());
    if (c.limit) std::snprintf(limit, sizeof limit, "%.6g", *c.limit);
    if (c.t_start && c.t_end) std::snprintf(when, sizeof when, "%.1f - %.1f", *c.t_start * 1e3, *c.t_end * 1e3);
    else if (c.t_start) std::snprintf(when, sizeof when, "%.1f", *c.t_start * 1e3);
    const char* pass = c.pass ? (*c.pass ? "ok" : "FAIL") : "-";
    std::snprintf(line, sizeof line, "%-17s %11s %9s  %-5s %-17s %s\n", c.name.c_str(), value, limit, pass, when,
                  c.error.empty() ? c.source.c_str() : c.error.c_str());
    out += line;
  }
  if (!e.filtered) out += "(channels used as given, not filtered)\n";
  return out;
}

void write_json_file(const std::string& path, const nlohmann::json& j) {
  // error_handler::replace: invalid UTF-8 from a scenario (yaml-cpp does not check it) becomes U+FFFD
  // instead of throwing after channels.csv is already in place.
  io::write_file_atomically(path, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n');
}

}  // namespace occusim::output
