// `belts:` section of a scenario -> model::Model::belts (see model/belt.hpp, docs/belts.md).
//
//   belts:
//     - name: three_point
//       points:                                  # in webbing order, at least 2
//         - {vehicle: [x, y, z], name: retractor}  # vehicle axes, from the vehicle origin [m]
//         - {segment: upper_torso, point: [x, y, z]}  # segment axes, from its mass centre [m]
//       parts: [{name: shoulder, from: 0, to: 3}]  # point indices or point names
//       stiffness: 1.43e5        # N per unit strain, or [[strain, N], ...]
//       damping: 0               # N s (per unit strain rate)
//       slack: 0.0               # m   | pretension: N (not both)
//       load_limiter: {force: 4000, payout_damping: 10}
//       pretensioner: {start: 0.005, duration: 0.01, length: 0.08}
#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "occusim/scenario/load_parts.hpp"

namespace occusim::scenario::detail {

void read_attachment_point(Reader& r, const Field& f, const model::Model& m, int& segment, Vec3& p) {
  const auto vehicle = r.optional(f, "vehicle");
  const auto body = r.optional(f, "segment");
  const auto point = r.optional(f, "point");
  if (vehicle && body) {
    r.error(body->key_mark, body->path,
            "a point is either on the vehicle (`vehicle: [x, y, z]`) or on a body (`segment` + `point`), not both");
  } else if (vehicle) {
    segment = -1;
    if (const auto v = r.vec3(*vehicle)) p = *v;
    if (point) r.error(point->key_mark, point->path, "`point` belongs to body points; a vehicle point is given by `vehicle: [x, y, z]`");
  } else if (body) {
    if (const auto k = read_segment_ref(r, *body, m)) segment = *k;
    if (const auto pt = r.required(f, "point"))
      if (const auto v = r.vec3(*pt)) p = *v;
  } else {
    r.error(f, "missing `vehicle: [x, y, z]` (a point fixed in the vehicle, vehicle axes, m) or "
               "`segment: NAME` with `point: [x, y, z]` (segment axes from its mass centre, m)");
  }
}

namespace {

// A belt point: an attachment point (read_attachment_point) with an optional `name`.
bool read_point(Reader& r, const Field& f, const model::Model& m, model::BeltPoint& out) {
  if (!r.expect_map(f)) return false;
  const std::size_t errors = r.error_count();
  r.check_keys(f, {"vehicle", "segment", "point", "name"});
  read_attachment_point(r, f, m, out.segment, out.p);
  if (const auto n = r.optional(f, "name"))
    if (const auto s = read_channel_name(r, *n)) out.name = *s;
  return r.error_count() == errors;
}

void read_points(Reader& r, const Field& belt, const model::Model& m, model::Belt& b) {
  const auto list = r.required(belt, "points");
  if (!list) return;
  if (!r.expect_list(*list, 2)) return;
  bool any_body = false, ok = true;
  for (const Field& item : r.items(*list)) {
    model::BeltPoint pt;
    ok = read_point(r, item, m, pt) && ok;
    for (std::size_t j = 0; j < b.points.size(); ++j)
      if (!pt.name.empty() && b.points[j].name == pt.name)
        r.error(item, "duplicate point name \"" + pt.name + "\" (also points[" + std::to_string(j) + "])");
    any_body = any_body || pt.on_body();
    b.points.push_back(pt);
  }
  if (ok && !any_body)
    r.error(*list, "every point is fixed in the vehicle, so the belt cannot act on the occupant; "
                   "route it through at least one body point (`segment` + `point`)");
}

// A point by index (0 .. n-1) or by its `name`.
std::optional<int> read_point_ref(Reader& r, const Field& f, const model::Belt& b) {
  const int n = static_cast<int>(b.points.size());
  int index = 0;
  if (f.node.IsScalar() && YAML::convert<int>::decode(f.node, index)) {
    if (index >= 0 && index < n) return index;
    r.error(f, "point index " + std::to_string(index) + " is out of range; the belt has points 0 to " +
                   std::to_string(n - 1));
    return std::nullopt;
  }
  const auto name = r.string(f);
  if (!name) return std::nullopt;
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) {
    if (b.points[i].name == *name) return i;
    if (!b.points[i].name.empty()) names.push_back(b.points[i].name);
  }
  const auto hint = suggest(*name, names);
  r.error(f, "unknown point \"" + *name + "\"; " + (hint ? "did you mean \"" + *hint + "\"? " : "") +
                 "expected a point index 0 to " + std::to_string(n - 1) +
                 (names.empty() ? "" : " or one of the point names: " + closest_names(*name, names)));
  return std::nullopt;
}

// One part {name, from, to}; false after reporting a mistake.
bool read_part(Reader& r, const Field& item, const model::Belt& b, model::BeltPart& out) {
  if (!r.expect_map(item)) return false;
  r.check_keys(item, {"name", "from", "to"});
  const auto name = r.required(item, "name");
  const auto from = r.required(item, "from");
  const auto to = r.required(item, "to");
  const auto n = name ? read_channel_name(r, *name) : std::nullopt;
  const auto i = from ? read_point_ref(r, *from, b) : std::nullopt;
  const auto j = to ? read_point_ref(r, *to, b) : std::nullopt;
  if (!n || !i || !j) return false;
  out = {*n, *i, *j};
  if (out.from < out.to) return true;
  r.error(*to, "`to` (point " + std::to_string(out.to) + ") must come after `from` (point " +
                   std::to_string(out.from) + ") along the webbing");
  return false;
}

void read_parts(Reader& r, const Field& belt, model::Belt& b) {
  const auto list = r.optional(belt, "parts");
  if (!list || !r.expect_list(*list, 1)) return;
  for (const Field& item : r.items(*list)) {
    model::BeltPart part;
    if (!read_part(r, item, b, part)) continue;
    for (const model::BeltPart& other : b.parts)
      if (other.name == part.name) r.error(*r.optional(item, "name"), "duplicate part name \"" + part.name + "\"");
    b.parts.push_back(part);
  }
}

// Force-strain table: strain >= 0 increasing, force from 0, nondecreasing, rising at its end.
void read_stiffness_table(Reader& r, const Field& f, model::Table& t) {
  if (!read_table(r, f, t)) return;
  const std::size_t n = t.x.size();
  if (n < 2) {
    r.error(f, "a force-strain table needs at least 2 points [[strain, N], ...], found " + describe(f.node));
    return;
  }
  if (t.y[0] != 0.0)
    r.error(r.items(f)[0], "the first force must be 0 (the webbing is unloaded at the start of its curve), found " +
                               fmt(t.y[0]) + " N");
  for (std::size_t i = 1; i < n; ++i)
    if (t.y[i] < t.y[i - 1])
      r.error(r.items(f)[i], "force " + fmt(t.y[i]) + " N is below the previous " + fmt(t.y[i - 1]) +
                                 " N; the tension must not decrease with strain");
  if (!(t.y[n - 1] > t.y[n - 2]))
    r.error(r.items(f)[n - 1], "the last stretch of the table must rise (it is extended with its slope beyond the table)");
}

void read_law(Reader& r, const Field& belt, model::Belt& b) {
  if (const auto k = r.required(belt, "stiffness")) {
    if (k->node.IsSequence()) {
      read_stiffness_table(r, *k, b.table);
    } else if (k->node.IsScalar()) {
      if (const auto v = r.number(*k, Limit::Positive)) b.stiffness = *v;
    } else {
      r.error(*k, "expected a stiffness in N per unit strain or a table [[strain, N], ...], found " + describe(k->node));
    }
  }
  r.get(belt, "damping", b.damping, Limit::NonNegative);
}

void read_initial_tension(Reader& r, const Field& belt, model::Belt& b) {
  const auto slack = r.optional(belt, "slack");
  const auto pretension = r.optional(belt, "pretension");
  if (slack && pretension) {
    r.error(pretension->key_mark, pretension->path,
            "give either `slack` (m of extra webbing) or `pretension` (N of initial tension), not both");
    return;
  }
  r.get(belt, "slack", b.slack, Limit::NonNegative);
  r.get(belt, "pretension", b.pretension, Limit::NonNegative);
}

void read_limiter(Reader& r, const Field& belt, model::Belt& b) {
  const auto f = r.optional(belt, "load_limiter");
  if (!f || !r.expect_map(*f)) return;
  r.check_keys(*f, {"force", "payout_damping"});
  if (const auto force = r.required(*f, "force"))
    if (const auto v = r.number(*force, Limit::Positive)) b.limiter.force = *v;
  r.get(*f, "payout_damping", b.limiter.payout_damping, Limit::Positive);
  if (b.limiter.active() && b.pretension >= b.limiter.force)
    r.error(*r.optional(belt, "pretension"), "pretension " + fmt(b.pretension) + " N is not below the load limiter's " +
                                                 fmt(b.limiter.force) + " N");
}

void read_pretensioner(Reader& r, const Field& belt, model::Belt& b) {
  const auto f = r.optional(belt, "pretensioner");
  if (!f || !r.expect_map(*f)) return;
  r.check_keys(*f, {"start", "duration", "length"});
  const auto start = r.required(*f, "start");
  const auto duration = r.required(*f, "duration");
  const auto length = r.required(*f, "length");
  const auto t0 = start ? r.number(*start, Limit::NonNegative) : std::nullopt;
  const auto dt = duration ? r.number(*duration, Limit::Positive) : std::nullopt;
  const auto l = length ? r.number(*length, Limit::Positive) : std::nullopt;
  if (t0 && dt && l) b.pretensioner = {*t0, *dt, *l};
}

bool read_belt(Reader& r, const Field& f, const model::Model& m, model::Belt& b) {
  if (!r.expect_map(f)) return false;
  const std::size_t errors = r.error_count();
  r.check_keys(f, {"name", "points", "parts", "stiffness", "damping", "slack", "pretension", "load_limiter",
                   "pretensioner"});
  if (const auto n = r.required(f, "name"))
    if (const auto s = read_channel_name(r, *n)) b.name = *s;
  for (const model::Belt& other : m.belts)
    if (!b.name.empty() && other.name == b.name) r.error(*r.optional(f, "name"), "duplicate belt name \"" + b.name + "\"");
  read_points(r, f, m, b);
  read_parts(r, f, b);
  read_law(r, f, b);
  read_initial_tension(r, f, b);
  read_limiter(r, f, b);
  read_pretensioner(r, f, b);
  return r.error_count() == errors;
}

}  // namespace

// The checks that need a pose (coincident points, a pretensioner longer than the webbing) are made
// where the belts are fitted to it: setup::fit_elements, which the loader runs on the initial state.
void read_belts(Reader& r, const Field& root, model::Model& m) {
  const auto list = r.optional(root, "belts");
  if (!list || !r.expect_list(*list)) return;
  for (const Field& item : r.items(*list)) {
    model::Belt b;
    if (read_belt(r, item, m, b)) m.belts.push_back(std::move(b));
  }
}

}  // namespace occusim::scenario::detail
