#include "occusim/model/belt.hpp"

#include <algorithm>

#include "occusim/model/model.hpp"

namespace occusim::model {

double Pretensioner::retraction(double t) const {
  if (!active()) return 0.0;
  const double s = std::clamp((t - start) / duration, 0.0, 1.0);
  return length * s * s * (3.0 - 2.0 * s);  // smoothstep: 0 -> length, zero rate at both ends
}

double Pretensioner::retraction_rate(double t) const {
  if (!active() || t <= start || t >= start + duration) return 0.0;
  const double s = (t - start) / duration;
  return length * 6.0 * s * (1.0 - s) / duration;
}

namespace {
std::string base_label(const Belt& b, int i, const std::vector<std::string>& segment_names) {
  const BeltPoint& p = b.points[i];
  if (!p.name.empty()) return p.name;
  if (p.on_body()) return segment_names[p.segment];
  return "p" + std::to_string(i);
}
}  // namespace

std::string belt_point_label(const Belt& b, int i, const std::vector<std::string>& segment_names) {
  const std::string base = base_label(b, i, segment_names);
  for (int j = 0; j < static_cast<int>(b.points.size()); ++j)
    if (j != i && b.points[j].on_body() && base_label(b, j, segment_names) == base)
      return base + "_" + std::to_string(i);
  return base;
}

void register_belts(Model& m) {
  std::vector<std::string> segment_names;
  for (const Segment& s : m.segments) segment_names.push_back(s.name);
  for (Belt& b : m.belts) {
    auto& ch = m.element_channels;
    const int index = static_cast<int>(&b - m.belts.data());
    const auto add = [&](const std::string& name, const char* unit) {
      ch.push_back({name, unit, ElementKind::belts, index});
      return static_cast<int>(ch.size()) - 1;
    };
    b.state_offset = m.nw;
    const std::string pre = "belt." + b.name + ".";
    BeltChannels& c = b.channels;
    c.tension = add(pre + "tension", "N");
    c.length = add(pre + "length", "m");
    c.strain = add(pre + "strain", "1");
    c.payout = c.retraction = -1;
    if (b.limiter.active()) {
      c.payout = add(pre + "payout", "m");
      m.nw += 1;  // the paid-out webbing length
    }
    if (b.pretensioner.active()) c.retraction = add(pre + "retraction", "m");
    c.parts = static_cast<int>(ch.size());
    for (const BeltPart& part : b.parts) {
      add(pre + part.name + ".tension", "N");
      add(pre + part.name + ".length", "m");
    }
    c.points = static_cast<int>(ch.size());
    for (int i = 0; i < static_cast<int>(b.points.size()); ++i) {
      if (!b.points[i].on_body()) continue;
      const std::string label = pre + belt_point_label(b, i, segment_names) + ".force.veh.";
      for (const char* axis : {"x", "y", "z"}) add(label + axis, "N");
    }
  }
}

}  // namespace occusim::model
