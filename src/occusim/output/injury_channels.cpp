#include "occusim/output/injury_channels.hpp"

#include <stdexcept>

#include "occusim/injury/limits.hpp"

namespace occusim::output {

namespace {

// The name given, else the default if the model has it, else "" (criterion left out).
std::string pick(const std::string& given, const std::string& fallback, bool exists) {
  if (!given.empty()) return given;
  return exists ? fallback : "";
}

bool has_joint(const model::Model& m, const std::string& name) {
  for (const auto& s : m.segments)
    if (s.joint_name == name) return true;
  return false;
}

std::array<std::string, 3> xyz(const std::string& prefix) { return {prefix + ".x", prefix + ".y", prefix + ".z"}; }

}  // namespace

injury::ChannelMap injury_channel_map(const model::Model& m, const scenario::InjurySpec& spec) {
  injury::ChannelMap map;
  const std::string head = pick(spec.head, "head", m.find_segment("head") >= 0);
  const std::string chest = pick(spec.chest, "upper_torso", m.find_segment("upper_torso") >= 0);
  const std::string neck = pick(spec.upper_neck, "head_neck", has_joint(m, "head_neck"));
  if (!head.empty()) {
    map.head_acc = xyz(head + ".cg.acc.inertial");  // kinematic acceleration (gravity not included)
    map.head_angvel = xyz(head + ".angvel.local");  // head axes
  }
  if (!chest.empty()) map.chest_acc = xyz(chest + ".cg.acc.inertial");
  if (!neck.empty()) {
    map.neck_fx = neck + ".load.force.x";
    map.neck_fz = neck + ".load.force.z";
    map.neck_my = neck + ".load.moment.y";
  }
  const std::string fl = pick(spec.femur_left, "hip_left", has_joint(m, "hip_left"));
  const std::string fr = pick(spec.femur_right, "hip_right", has_joint(m, "hip_right"));
  if (!fl.empty()) map.femur_left = fl + ".load.force.z";
  if (!fr.empty()) map.femur_right = fr + ".load.force.z";
  map.acc_to_g = 1.0 / 9.80665;
  map.oc_offset = spec.neck_moment_offset;
  for (const auto& e : m.element_channels)
    if (const double cfc = restraint_peak_cfc(e.name, e.unit); cfc > 0.0) map.peaks.push_back({e.name, cfc});
  return map;
}

double restraint_peak_cfc(const std::string& name, const std::string& unit) {
  if (unit != "N" && unit != "N m") return 0.0;
  if (name.rfind("belt.", 0) == 0) return injury::limits::kCfcBelt;
  for (const char* prefix : {"seat.", "plane.", "contact.", "joint_restraint."})
    if (name.rfind(prefix, 0) == 0) return injury::limits::kCfcOtherLoads;
  return 0.0;
}

InjuryRecorder::InjuryRecorder(const std::vector<sim::Channel>& channels, const injury::ChannelMap& map) : map_(map) {
  std::vector<std::string> wanted;
  for (const auto* group : {&map.head_acc, &map.head_angvel, &map.chest_acc})
    for (const auto& n : *group) wanted.push_back(n);
  for (const auto& n : {map.neck_fx, map.neck_fz, map.neck_my, map.femur_left, map.femur_right}) wanted.push_back(n);
  for (const auto& p : map.peaks) wanted.push_back(p.name);
  for (const auto& n : wanted) {
    if (n.empty() || h_.find(n) >= 0) continue;
    std::size_t c = 0;
    while (c < channels.size() && channels[c].name != n) ++c;
    if (c == channels.size()) throw std::invalid_argument("injury criteria: no output channel \"" + n + "\"");
    index_.push_back(c);
    h_.names.push_back(n);
    h_.units.push_back(channels[c].unit);
  }
  h_.columns.resize(index_.size());
}

void InjuryRecorder::record(const std::vector<double>& row) {
  if (first_) h_.t0 = row[0];
  first_ = false;
  for (std::size_t j = 0; j < index_.size(); ++j) h_.columns[j].push_back(row[index_[j]]);
}

injury::TimeHistory InjuryRecorder::history(double rate) const {
  injury::TimeHistory h = h_;
  h.dt = 1.0 / rate;
  return h;
}

injury::Evaluation InjuryRecorder::evaluate(double rate) const {
  if (h_.columns.empty() || h_.columns.front().size() < 2) return {};
  return injury::evaluate(history(rate), map_, true);
}

}  // namespace occusim::output
