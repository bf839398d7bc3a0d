// `occusim injury CSV`: the injury criteria of any time history (a run's channels.csv, or measured
// test data with its own column names), the same evaluation as `occusim run` (injury/evaluate.hpp).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "cli.hpp"
#include "occusim/output/injury_channels.hpp"
#include "occusim/output/summary.hpp"
#include "occusim/output/time_history_csv.hpp"

namespace occusim::cli {

namespace {

struct InjuryArgs {
  std::string file, json, time = "time", time_unit = "s", acc_unit = "m/s^2";
  std::string head_acc = "head.cg.acc.inertial.x,head.cg.acc.inertial.y,head.cg.acc.inertial.z";
  std::string head_angvel = "head.angvel.local.x,head.angvel.local.y,head.angvel.local.z";
  std::string chest_acc = "upper_torso.cg.acc.inertial.x,upper_torso.cg.acc.inertial.y,upper_torso.cg.acc.inertial.z";
  std::string neck_fx = "head_neck.load.force.x", neck_fz = "head_neck.load.force.z",
              neck_my = "head_neck.load.moment.y";
  std::string femur_left = "hip_left.load.force.z", femur_right = "hip_right.load.force.z";
  std::vector<std::string> peaks;
  double oc_offset = 0.0;
  bool no_filter = false;
  std::vector<std::string> given;  // options the user set (their columns must exist)
};

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

// The columns of one criterion: all present -> kept; a default that is absent -> left out;
// a column the user named that is absent -> error.
bool columns_ok(const injury::TimeHistory& h, const std::vector<std::string>& cols, bool user_given) {
  for (const auto& c : cols)
    if (h.find(c) < 0) {
      if (user_given) throw std::runtime_error("no column \"" + c + "\" in the CSV header");
      return false;
    }
  return true;
}

// The filter class of `--peak COLUMN:CFC`: a positive, finite number of Hz, the whole text (issue 18,
// item 14: CFC 0 or NaN had left the channel unfiltered silently, "abc" said only "stod").
double peak_cfc(const std::string& option, const std::string& text) {
  double cfc = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, cfc);
  if (ec != std::errc() || ptr != end || !std::isfinite(cfc) || !(cfc > 0.0))
    throw std::runtime_error("--peak " + option + ": the filter class \"" + text +
                             "\" is not a positive number of Hz; expected COLUMN or COLUMN:CFC, e.g. " +
                             "COLUMN:60 (belts), 180, 600 or 1000 (SAE J211-1)");
  return cfc;
}

bool given(const InjuryArgs& a, const std::string& opt) {
  return std::find(a.given.begin(), a.given.end(), opt) != a.given.end();
}

injury::ChannelMap channel_map(const InjuryArgs& a, const injury::TimeHistory& h) {
  injury::ChannelMap m;
  const auto triple = [&](const std::string& value, const std::string& opt, std::array<std::string, 3>& dst) {
    const auto cols = split_commas(value);
    if (cols.size() != 3) throw std::runtime_error(opt + ": expected three comma-separated columns X,Y,Z");
    if (columns_ok(h, cols, given(a, opt))) dst = {cols[0], cols[1], cols[2]};
  };
  triple(a.head_acc, "--head-acc", m.head_acc);
  triple(a.head_angvel, "--head-angvel", m.head_angvel);
  triple(a.chest_acc, "--chest-acc", m.chest_acc);
  const bool neck_given = given(a, "--neck-fx") || given(a, "--neck-fz") || given(a, "--neck-my");
  if (columns_ok(h, {a.neck_fx, a.neck_fz, a.neck_my}, neck_given))
    m.neck_fx = a.neck_fx, m.neck_fz = a.neck_fz, m.neck_my = a.neck_my;
  if (columns_ok(h, {a.femur_left}, given(a, "--femur-left"))) m.femur_left = a.femur_left;
  if (columns_ok(h, {a.femur_right}, given(a, "--femur-right"))) m.femur_right = a.femur_right;
  m.acc_to_g = a.acc_unit == "g" ? 1.0 : 1.0 / 9.80665;
  m.oc_offset = a.oc_offset;
  for (const auto& p : a.peaks) {
    const auto colon = p.rfind(':');
    const std::string name = colon == std::string::npos ? p : p.substr(0, colon);
    const double cfc = colon == std::string::npos ? 60.0 : peak_cfc(p, p.substr(colon + 1));
    columns_ok(h, {name}, true);
    m.peaks.push_back({name, cfc});
  }
  if (a.peaks.empty())  // occusim's restraint-force channels, as `occusim run` reports them
    for (std::size_t c = 0; c < h.names.size(); ++c)
      if (const double cfc = output::restraint_peak_cfc(h.names[c], h.units[c]); cfc > 0.0)
        m.peaks.push_back({h.names[c], cfc});
  return m;
}

int run_injury(const InjuryArgs& a) {
  try {
    const double scale = a.time_unit == "ms" ? 1e-3 : 1.0;
    const injury::TimeHistory h = output::read_time_history_csv(a.file, a.time, scale);
    const injury::Evaluation e = injury::evaluate(h, channel_map(a, h), !a.no_filter);
    std::cout << output::injury_table(e);
    for (const auto& p : e.peaks)
      std::cout << "peak " << p.channel << ": " << p.peak << " " << p.unit << " at " << p.time * 1e3 << " ms\n";
    if (!a.json.empty()) output::write_json_file(a.json, output::injury_json(e));
    for (const auto& c : e.criteria)
      if (!c.error.empty()) return kExitUsage;
    return kExitOk;
  } catch (const std::exception& ex) {
    std::cerr << "occusim injury: " << ex.what() << "\n";
    return kExitUsage;
  }
}

}  // namespace

void add_injury(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "injury", "Injury criteria (HIC, 3 ms clip, Nij, neck and femur loads, BrIC) of a time-history CSV");
  auto a = std::make_shared<InjuryArgs>();
  cmd->add_option("csv", a->file, "CSV: header `name [unit]`, a uniform time column")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--time", a->time, "Time column")->capture_default_str();
  cmd->add_option("--time-unit", a->time_unit, "Unit of the time column")
      ->check(CLI::IsMember({"s", "ms"}))
      ->capture_default_str();
  cmd->add_option("--unit", a->acc_unit, "Unit of the acceleration columns")
      ->check(CLI::IsMember({"g", "m/s^2"}))
      ->capture_default_str();
  cmd->add_option("--head-acc", a->head_acc, "Head acceleration columns X,Y,Z (HIC15, HIC36; CFC 1000)")
      ->capture_default_str();
  cmd->add_option("--head-angvel", a->head_angvel,
                  "Head angular velocity columns X,Y,Z, rad/s, head axes (BrIC; CFC 60)")
      ->capture_default_str();
  cmd->add_option("--chest-acc", a->chest_acc, "Chest acceleration columns X,Y,Z (3 ms clip; CFC 180)")
      ->capture_default_str();
  cmd->add_option("--neck-fx", a->neck_fx, "Upper-neck shear force column, N (Nij; CFC 600)")->capture_default_str();
  cmd->add_option("--neck-fz", a->neck_fz, "Upper-neck axial force column, N, tension > 0")->capture_default_str();
  cmd->add_option("--neck-my", a->neck_my, "Upper-neck moment column, N m, flexion > 0")->capture_default_str();
  cmd->add_option("--oc-offset", a->oc_offset, "D [m] in Mocy = My - D Fx (Hybrid III 50th load cell: 0.01778)")
      ->capture_default_str();
  cmd->add_option("--femur-left", a->femur_left, "Left femur axial force column, N, compression < 0 (CFC 600)")
      ->capture_default_str();
  cmd->add_option("--femur-right", a->femur_right, "Right femur axial force column")->capture_default_str();
  cmd->add_option("--peak", a->peaks,
                  "Report the peak of COLUMN, filtered at CFC (COLUMN or COLUMN:CFC, default CFC 60); without it: "
                  "every occusim restraint-force column");
  cmd->add_flag("--no-filter", a->no_filter, "The channels are already filtered: use them as they are");
  cmd->add_option("--json", a->json, "Also write the criteria as JSON (summary.json's injury and peaks keys)");
  cmd->callback([a, cmd, &exit_code] {
    for (const char* opt : {"--head-acc", "--head-angvel", "--chest-acc", "--neck-fx", "--neck-fz", "--neck-my",
                            "--femur-left", "--femur-right"})
      if (cmd->count(opt) > 0) a->given.emplace_back(opt);
    exit_code = run_injury(*a);
  });
}

}  // namespace occusim::cli
