// `plots:` -> Scenario::plots (scenario.hpp PlotSpec), and the default figures of a scenario
// without one. Channel names are checked against the model's channel list (sim/channels.hpp),
// so a typo is a scenario error with file, line and key path, not an empty figure later.
//
//   plots:
//     - name: shoulder_belt                 # figure file name: letters, digits, '_', '-'
//       title: "Shoulder-belt force"        # default: the name
//       x: {channel: time, unit: ms}        # default: time in ms
//       y:
//         - {channel: belt.shoulder.tension, label: "shoulder belt", unit: kN}
//         - head.cg.acc.veh.x               # a channel name alone: its own unit, scale 1
//
// A y (or x) entry's `unit` may name a unit the channel's unit converts to (ms, mm, g, kN, deg/s,
// ...; table below) and the scale follows; any other unit needs an explicit `scale`.
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "occusim/sim/channels.hpp"
#include "occusim/scenario/load_parts.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/math/units.hpp"

namespace occusim::scenario {

namespace {

using units::kDegPerRad;
using units::kStandardGravity;

// Factor from a channel's unit to a display unit, when it is a plain conversion.
std::optional<double> conversion(const std::string& from, const std::string& to) {
  if (from == to) return 1.0;
  static const std::map<std::pair<std::string, std::string>, double> table = {
      {{"s", "ms"}, 1e3},           {{"m", "mm"}, 1e3},          {{"m", "cm"}, 1e2},
      {{"m/s", "km/h"}, 3.6},       {{"m/s", "mm/s"}, 1e3},      {{"m/s^2", "g"}, 1.0 / kStandardGravity},
      {{"N", "kN"}, 1e-3},          {{"N m", "kN m"}, 1e-3},     {{"rad/s", "deg/s"}, kDegPerRad},
      {{"rad/s^2", "deg/s^2"}, kDegPerRad}, {{"deg", "rad"}, 1.0 / kDegPerRad}, {{"1", "%"}, 100.0}};
  const auto it = table.find({from, to});
  if (it == table.end()) return std::nullopt;
  return it->second;
}

std::string conversions_from(const std::string& from) {
  std::vector<std::string> out;
  for (const char* to : {"ms", "mm", "cm", "km/h", "mm/s", "g", "kN", "kN m", "deg/s", "deg/s^2", "rad", "%"})
    if (conversion(from, to)) out.emplace_back(to);
  return out.empty() ? "none" : join(out);
}

struct ChannelIndex {
  std::vector<std::string> names;
  std::map<std::string, std::string> unit_of;
  ChannelIndex(const model::Model& m, const sim::ChannelSpec& spec) {
    for (const auto& c : sim::channel_list(m, spec)) {
      names.push_back(c.name);
      unit_of[c.name] = c.unit;
    }
  }
  bool has(const std::string& name) const { return unit_of.count(name) > 0; }
};

// The channel of an axis entry: reported at the entry's path ("plots[0].y[1]").
std::optional<std::string> read_channel(Reader& r, const Field& entry, const Field& value, const ChannelIndex& ix) {
  const auto name = r.string(value);
  if (!name) return std::nullopt;
  if (ix.has(*name)) return name;
  const auto hint = suggest(*name, ix.names);
  r.error(value.mark, entry.path,
          "unknown channel \"" + *name + "\"; " + (hint ? "did you mean \"" + *hint + "\"? " : "") +
              "expected a channel name without its [unit] (`occusim channels " + r.file() + "` lists them)");
  return std::nullopt;
}

// unit and scale of an entry whose channel is in `unit`: see the file comment.
bool read_unit_and_scale(Reader& r, const Field& entry, PlotAxis& a, const std::string& channel_unit) {
  const auto unit = r.optional(entry, "unit");
  const bool has_scale = r.get(entry, "scale", a.scale);
  if (unit) {
    const auto u = r.string(*unit);
    if (!u) return false;
    a.unit = *u;
    if (has_scale) return true;
    if (const auto f = conversion(channel_unit, *u)) {
      a.scale = *f;
      return true;
    }
    r.error(*unit, "cannot convert the channel's unit [" + channel_unit + "] to [" + *u +
                       "] by itself; give `scale` (value * scale is shown in unit) or one of: " +
                       conversions_from(channel_unit));
    return false;
  }
  a.unit = channel_unit;
  if (has_scale && std::abs(a.scale) != 1.0) {
    r.error(entry, "a scale of " + fmt(a.scale) + " changes the unit: give `unit` (the unit of value * scale)");
    return false;
  }
  return true;
}

// A series or x-axis entry: a channel name, or {channel, label, unit, scale}.
std::optional<PlotAxis> read_axis(Reader& r, const Field& entry, const ChannelIndex& ix) {
  PlotAxis a;
  if (entry.node.IsScalar()) {
    const auto ch = read_channel(r, entry, entry, ix);
    if (!ch) return std::nullopt;
    a.channel = a.label = *ch;
    a.unit = ix.unit_of.at(*ch);
    return a;
  }
  if (!r.expect_map(entry)) return std::nullopt;
  r.check_keys(entry, {"channel", "label", "unit", "scale"});
  const auto value = r.required(entry, "channel");
  if (!value) return std::nullopt;
  const auto ch = read_channel(r, entry, *value, ix);
  if (!ch) return std::nullopt;
  a.channel = a.label = *ch;
  r.get(entry, "label", a.label);
  if (!read_unit_and_scale(r, entry, a, ix.unit_of.at(*ch))) return std::nullopt;
  return a;
}

PlotAxis time_in_ms() { return {"time", "time", "ms", 1e3}; }

std::optional<PlotSpec> read_plot(Reader& r, const Field& f, const ChannelIndex& ix) {
  if (!r.expect_map(f)) return std::nullopt;
  r.check_keys(f, {"name", "title", "x", "y"});
  PlotSpec p;
  const auto name_field = r.required(f, "name");
  const auto name = name_field ? detail::read_channel_name(r, *name_field) : std::nullopt;
  if (name) p.name = *name;
  p.title = p.name;
  r.get(f, "title", p.title);
  p.x = time_in_ms();
  bool ok = name.has_value();
  if (const auto x = r.optional(f, "x")) {
    const auto a = read_axis(r, *x, ix);
    ok = ok && a;
    if (a) p.x = *a;
  }
  const auto y = r.required(f, "y");
  if (!y || !r.expect_list(*y, 1)) return std::nullopt;
  for (const Field& e : r.items(*y)) {
    const auto a = read_axis(r, e, ix);
    ok = ok && a;
    if (a) p.y.push_back(*a);
  }
  if (!ok) return std::nullopt;
  return p;
}

}  // namespace

namespace detail {

void read_plots(Reader& r, const Field& root, const model::Model& m, const sim::ChannelSpec& spec,
                std::vector<PlotSpec>& out) {
  const auto f = r.optional(root, "plots");
  if (!f) {
    out = default_plots(m, spec);
    return;
  }
  if (!r.expect_list(*f)) return;
  const ChannelIndex ix(m, spec);
  std::set<std::string> names;
  for (const Field& item : r.items(*f)) {
    const auto p = read_plot(r, item, ix);
    if (!p) continue;
    if (!names.insert(p->name).second) {
      const auto name_field = r.optional(item, "name");
      r.error(name_field ? *name_field : item,
              "duplicate plot name \"" + p->name + "\"; each plot is one figure file, NAME.svg");
      continue;
    }
    out.push_back(*p);
  }
}

}  // namespace detail

std::vector<PlotSpec> default_plots(const model::Model& m, const sim::ChannelSpec& spec) {
  const ChannelIndex ix(m, spec);
  const auto series = [&](std::vector<PlotAxis> ys) {
    std::vector<PlotAxis> kept;
    for (auto& a : ys)
      if (ix.has(a.channel)) kept.push_back(std::move(a));
    return kept;
  };
  const double g = 1.0 / kStandardGravity;
  std::vector<PlotSpec> plots;
  const auto add = [&](std::string name, std::string title, std::vector<PlotAxis> ys) {
    auto kept = series(std::move(ys));
    if (!kept.empty()) plots.push_back({std::move(name), std::move(title), time_in_ms(), std::move(kept)});
  };
  add("vehicle_pulse", "Vehicle acceleration (vehicle axes)",
      {{"vehicle.acc.veh.x", "x", "g", g}, {"vehicle.acc.veh.y", "y", "g", g}});
  for (const char* seg : {"head", "upper_torso"}) {
    const std::string s = seg;
    add(s + "_acceleration", (s == "head" ? "Head" : "Chest (upper torso)") + std::string(" acceleration (inertial axes)"),
        {{s + ".cg.acc.inertial.x", "x", "g", g}, {s + ".cg.acc.inertial.y", "y", "g", g},
         {s + ".cg.acc.inertial.z", "z", "g", g}});
  }
  std::vector<PlotAxis> belts, pans;
  for (const auto& b : m.belts) belts.push_back({"belt." + b.name + ".tension", b.name, "kN", 1e-3});
  add("belt_forces", "Belt tension", belts);
  for (const auto& s : m.seat.surfaces) pans.push_back({"seat." + s.name + ".force.veh.z", s.name + " (-z, up)", "kN", -1e-3});
  add("seat_forces", "Seat force on the occupant, upward (-z)", pans);
  add("head_pitch", "Head pitch relative to the vehicle and to the chest",
      {{"head.angle.veh.beta", "relative to the vehicle", "deg", 1.0},
       {"head.angle.upper_torso.beta", "relative to the chest", "deg", 1.0}});
  add("head_excursion", "Head position relative to the vehicle",
      {{"head.cg.pos.veh.x", "x (forward)", "mm", 1e3}, {"head.cg.pos.veh.y", "y (right)", "mm", 1e3},
       {"head.cg.pos.veh.z", "z (down)", "mm", 1e3}});
  return plots;
}

}  // namespace occusim::scenario
