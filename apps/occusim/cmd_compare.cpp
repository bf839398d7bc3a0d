// `occusim compare SIM.csv:COLUMN TEST.csv:COLUMN`: the ISO/TS 18571 rating of a computed signal
// (the comparison) against a measured one (the reference), both resampled onto one uniform grid.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "occusim/compare/curve.hpp"
#include "occusim/compare/iso18571.hpp"
#include "occusim/output/summary.hpp"

namespace occusim::cli {

namespace {

struct Side {
  std::string spec;            // FILE:COLUMN
  std::string time_column;     // "" = the first column
  std::string time_unit;       // "" = the header's, else s
  std::string unit;            // "" = the header's, else as is
  double scale = 1.0;          // extra factor on the values (e.g. -1 for an opposite axis)
};

struct CompareArgs {
  Side sim, test;
  double from = -1e300, to = 1e300;  // interval [s]; default: where both curves exist
  double rate = 10000.0;             // Hz: ISO/TS 18571 asks for 10 kHz
  std::string json;                  // write the rating here too
};

compare::SiUnit unit_or_throw(const std::string& unit, const std::string& what) {
  const auto u = compare::si_unit(unit);
  if (!u)
    throw std::runtime_error(what + ": unknown unit \"" + unit +
                             "\"; expected one of: s ms m cm mm m/s km/h m/s^2 g rad deg rad/s deg/s "
                             "rad/s^2 deg/s^2 N kN \"N m\" kg");
  return *u;
}

// The curve in SI units (times in s); `dimension` receives what its values measure.
compare::Curve read_side(const Side& s, std::string& dimension) {
  const auto colon = s.spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == s.spec.size())
    throw std::runtime_error("\"" + s.spec + "\": expected FILE.csv:COLUMN");
  compare::Curve c = compare::read_curve(s.spec.substr(0, colon), s.spec.substr(colon + 1), s.time_column);
  const auto tu = unit_or_throw(s.time_unit.empty() ? (c.time_unit.empty() ? "s" : c.time_unit) : s.time_unit,
                                s.spec + " time");
  if (tu.dimension != "time") throw std::runtime_error(s.spec + ": the time unit is not a time");
  const auto vu = unit_or_throw(s.unit.empty() ? c.unit : s.unit, s.spec);
  for (double& t : c.t) t *= tu.factor;
  for (double& y : c.y) y *= vu.factor * s.scale;
  dimension = vu.dimension;
  return c;
}

nlohmann::json to_json(const CompareArgs& a, const compare::Iso18571Rating& r, double t0, double t1) {
  return {{"metric", "ISO/TS 18571"},    {"comparison", a.sim.spec}, {"reference", a.test.spec},
          {"interval", {t0, t1}},        {"rate", a.rate},           {"corridor", r.corridor},
          {"phase", r.phase},            {"magnitude", r.magnitude}, {"slope", r.slope},
          {"overall", r.overall},        {"grade", r.grade},         {"shift_s", r.shift / a.rate},
          {"correlation", r.correlation}, {"magnitude_error", r.magnitude_error},
          {"slope_error", r.slope_error}};
}

std::string span_text(const compare::Curve& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.6g, %.6g] s", c.t.front(), c.t.back());
  return buf;
}

// Why [t0, t1] cannot be rated, or "": the curves do not overlap, --from/--to leave nothing, or the
// rate gives more samples than a rating takes (compare::kMaxRatingSamples; issue 18, item 10).
std::string interval_problem(const CompareArgs& a, const compare::Curve& sim, const compare::Curve& test, double t0,
                             double t1) {
  if (std::max(sim.t.front(), test.t.front()) >= std::min(sim.t.back(), test.t.back()))
    return "the curves do not overlap in time: " + a.sim.spec + " covers " + span_text(sim) + ", " + a.test.spec +
           " covers " + span_text(test) + " (SI units); check the time columns and units";
  if (!(t1 > t0))
    return "--from/--to leave nothing where both curves exist (" + std::to_string(t0) + " to " + std::to_string(t1) +
           " s)";
  const double samples = compare::uniform_count(t0, t1, 1.0 / a.rate);
  if (samples > static_cast<double>(compare::kMaxRatingSamples)) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "--rate %.6g Hz over %.6g..%.6g s gives %.4g samples, more than the %zu a rating takes: "
                  "lower --rate (ISO/TS 18571 asks for 10 kHz) or narrow --from/--to",
                  a.rate, t0, t1, samples, compare::kMaxRatingSamples);
    return buf;
  }
  return "";
}

int compare_curves(const CompareArgs& a) {
  compare::Curve sim, test;
  try {
    std::string dim_sim, dim_test;
    sim = read_side(a.sim, dim_sim);
    test = read_side(a.test, dim_test);
    if (dim_sim != dim_test && dim_sim != "1" && dim_test != "1")
      throw std::runtime_error("the signals measure different things (" + dim_sim + " and " + dim_test +
                               "); check the columns or --sim-unit / --test-unit");
  } catch (const std::exception& e) {
    std::cerr << "occusim compare: " << e.what() << "\n";
    return kExitUsage;
  }
  const double t0 = std::max({a.from, sim.t.front(), test.t.front()});
  const double t1 = std::min({a.to, sim.t.back(), test.t.back()});
  if (const std::string why = interval_problem(a, sim, test, t0, t1); !why.empty()) {
    std::cerr << "occusim compare: " << why << "\n";
    return kExitUsage;
  }
  compare::Iso18571Rating r;
  try {
    const double dt = 1.0 / a.rate;
    r = compare::iso18571(compare::resample_uniform(test, t0, t1, dt), compare::resample_uniform(sim, t0, t1, dt), dt);
  } catch (const std::exception& e) {
    std::cerr << "occusim compare: " << e.what() << "\n";
    return kExitUsage;
  }
  std::printf("ISO/TS 18571: %s against %s (SI units), %.4f..%.4f s at %.0f Hz\n", a.sim.spec.c_str(), a.test.spec.c_str(),
              t0, t1, a.rate);
  std::printf("  corridor  %.3f\n  phase     %.3f  (shift %.4f s)\n  magnitude %.3f\n  slope     %.3f\n",
              r.corridor, r.phase, r.shift / a.rate, r.magnitude, r.slope);
  std::printf("  overall   %.3f  %s\n", r.overall, r.grade.c_str());
  if (!a.json.empty()) {
    try {  // a new file renamed into place (io::AtomicFile), never written through a symlink
      output::write_json_file(a.json, to_json(a, r, t0, t1));
    } catch (const std::exception& e) {
      std::cerr << "occusim compare: " << e.what() << "\n";
      return kExitUsage;
    }
  }
  return kExitOk;
}

void add_side_options(CLI::App* cmd, Side& s, const std::string& who) {
  cmd->add_option("--" + who + "-time", s.time_column, "Time column of the " + who + " file (default: the first)");
  cmd->add_option("--" + who + "-time-unit", s.time_unit, "Unit of that time column (default: its header's, else s)");
  cmd->add_option("--" + who + "-unit", s.unit,
                  "Unit of the " + who + " values (default: the header's \"[unit]\"); converted to SI");
  cmd->add_option("--" + who + "-scale", s.scale, "Extra factor on the " + who + " values (e.g. -1)")
      ->capture_default_str();
}

}  // namespace

void add_compare(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "compare", "ISO/TS 18571 rating (corridor, phase, magnitude, slope, overall, grade) of SIM against TEST");
  auto a = std::make_shared<CompareArgs>();
  cmd->add_option("sim", a->sim.spec, "Computed signal: FILE.csv:COLUMN (unit suffix optional)")->required();
  cmd->add_option("test", a->test.spec, "Reference signal: FILE.csv:COLUMN")->required();
  add_side_options(cmd, a->sim, "sim");
  add_side_options(cmd, a->test, "test");
  cmd->add_option("--from", a->from, "Start of the interval [s] (default: where both curves start)");
  cmd->add_option("--to", a->to, "End of the interval [s] (default: where the shorter curve ends)");
  cmd->add_option("--rate", a->rate, "Resampling rate [Hz]")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--json", a->json, "Also write the rating as JSON to this file");
  cmd->callback([a, &exit_code] { exit_code = compare_curves(*a); });
}

}  // namespace occusim::cli
