// `joint_restraints:` section of a scenario -> model::Model::joint_restraints (see model/joint_restraint.hpp,
// docs/joint-restraints.md). The built-in occupant's file may carry a `joint_restraints:` list too:
// those are read first (errors reported against the occupant's file), then the scenario's items
// modify them joint by joint (or add new ones); `occupant: {joint_restraints: none}` drops them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <tuple>

#include "occusim/dynamics/joint.hpp"
#include "occusim/dynamics/kinematics.hpp"
#include "occusim/forces/joint_restraint.hpp"
#include "occusim/model/data.hpp"
#include "occusim/model/state.hpp"
#include "occusim/scenario/load_parts.hpp"
#include "occusim/math/units.hpp"

namespace occusim::scenario::detail {

namespace {
using model::JointRestraint;
using model::JointType;
using model::RestraintAngles;
using model::RestraintAxis;

using units::kRadPerDeg;

// Where each restraint of the model was defined (for duplicates and merging).
struct Origin {
  bool builtin = false;
  std::string at;  // "file:line"
};

// A joint name (e.g. "head_neck") or a segment name -> segment index, with "did you mean".
std::optional<int> read_joint_ref(Reader& r, const Field& f, const model::Model& m) {
  const auto name = r.string(f);
  if (!name) return std::nullopt;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < m.segments.size(); ++k)
    if (m.segments[k].joint_name == *name) return static_cast<int>(k);
  for (std::size_t k = 0; k < m.segments.size(); ++k)
    if (m.segments[k].name == *name) return static_cast<int>(k);
  for (const auto& s : m.segments) names.push_back(s.joint_name);
  for (const auto& s : m.segments) names.push_back(s.name);
  const auto hint = suggest(*name, names);
  std::vector<std::string> joints(names.begin(), names.begin() + static_cast<long>(m.segments.size()));
  r.error(f, "unknown joint \"" + *name + "\"; " + (hint ? "did you mean \"" + *hint + "\"? " : "") +
                 "expected a joint name (" + closest_names(*name, joints) + ") or a segment name");
  return std::nullopt;
}

// The restraint's angles at the scenario's initial posture (for `neutral_deg: initial`).
Vec3 initial_angles(const model::Model& m, const JointRestraint& e) {
  const model::Segment& s = m.segments[static_cast<std::size_t>(e.segment)];
  if (e.angles != RestraintAngles::Coordinates)
    return forces::rotation_angles(e.angles, dynamics::joint_rotation(s, s.q0.data())).angle;
  Vec3 a = Vec3::Zero();
  for (int i = 0; i < e.n_axes; ++i) a(i) = s.q0(i);
  return a;
}

// `neutral_deg: hold` is resolved once every restraint is read (resolve_holds): until then the
// axis's neutral is NaN, and where it was asked for is kept for the error messages.
struct HoldSite {
  int segment = -1, axis = 0;
  Diagnostic at;  // Reader::site of the `hold`
};
using Holds = std::vector<HoldSite>;
constexpr double kHoldPending = std::numeric_limits<double>::quiet_NaN();

// A postural law: a stiffness or damping that rises with the torque its axis holds (Gomi & Osu
// 1998), value = at_zero_torque + per_torque_held |tau|, tau the gravity moment the axis carries in
// the initial posture (the moment `hold` balances), evaluated once all restraints are read
// (resolve_holds). The latest definition of a (segment, axis, quantity) wins; a number erases it.
enum class Quantity { Stiffness, Damping };
struct PosturalSite {
  double at_zero_torque = 0.0, per_torque_held = 0.0;
  Diagnostic at;  // Reader::site of the law
};
using PosturalKey = std::tuple<int, int, Quantity>;  // segment, axis, quantity
using Posturals = std::map<PosturalKey, PosturalSite>;

// What the restraints' reading leaves to resolve once all are read.
struct Pending {
  Holds holds;
  Posturals postural;
};

bool is_word(const Field& f, const char* word) { return f.node.IsScalar() && f.node.Scalar() == word; }

// `neutral_deg`: a number [deg], `initial` (the angle in the initial posture) or `hold` (pending).
std::optional<double> read_neutral(Reader& r, const Field& f, double initial) {
  if (is_word(f, "initial")) return initial;
  if (is_word(f, "hold")) return kHoldPending;
  if (!f.node.IsScalar()) {
    r.error(f, "expected an angle in degrees, `initial` or `hold`, found " + describe(f.node));
    return std::nullopt;
  }
  const auto v = r.number(f);
  if (!v) return std::nullopt;
  return *v * kRadPerDeg;
}

// `friction`: a Coulomb torque [N m], or {torque: N m, slip_rate: rad/s}.
void read_joint_friction(Reader& r, const Field& f, model::Friction& out) {
  if (f.node.IsScalar()) {
    if (const auto v = r.number(f, Limit::NonNegative)) out.mu = *v;
    return;
  }
  if (!r.expect_map(f)) return;
  r.check_keys(f, {"torque", "slip_rate"});
  if (const auto t = r.required(f, "torque"))
    if (const auto v = r.number(*t, Limit::NonNegative)) out.mu = *v;
  r.get(f, "slip_rate", out.v_slip, Limit::Positive);
}

// `limits_deg`: [lower, upper] in degrees, lower < upper; or `none`.
void read_limits(Reader& r, const Field& f, RestraintAxis& ax) {
  if (f.node.IsScalar() && f.node.Scalar() == "none") {
    ax.limit_lo = -std::numeric_limits<double>::infinity();
    ax.limit_hi = std::numeric_limits<double>::infinity();
    return;
  }
  const auto v = r.numbers(f, 2);
  if (!v) return;
  if (!((*v)[0] < (*v)[1])) {
    r.error(f, "limits out of order: the lower limit " + fmt((*v)[0]) + " deg must be below the upper " +
                   fmt((*v)[1]) + " deg");
    return;
  }
  ax.limit_lo = (*v)[0] * kRadPerDeg;
  ax.limit_hi = (*v)[1] * kRadPerDeg;
}

// Checks a torque-angle table (x in rad): non-decreasing torque through (0, 0). A one-sided table
// (x from >= 0) gets the point (0, 0) added in front when it starts later.
bool check_table(Reader& r, const Field& f, model::Table& t) {
  for (std::size_t i = 1; i < t.y.size(); ++i)
    if (t.y[i] < t.y[i - 1]) {
      r.error(f, "torque " + fmt(t.y[i]) + " N m at " + fmt(t.x[i] / kRadPerDeg) + " deg is below the previous " +
                     fmt(t.y[i - 1]) + " N m; a resisting torque must not decrease with the angle");
      return false;
    }
  if (t.x.front() > 0.0) {
    if (t.y.front() < 0.0) r.error(f, "a table from positive angles needs torques >= 0 (odd extension)");
    t.x.insert(t.x.begin(), 0.0);
    t.y.insert(t.y.begin(), 0.0);
  }
  const double scale = std::max(std::abs(t.y.front()), std::abs(t.y.back()));
  const double at_zero = t(0.0);
  if (t.x.front() < 0.0 && !(t.x.back() > 0.0)) {
    r.error(f, "a table with negative angles must span angle 0 (give negative and positive angles)");
    return false;
  }
  if (std::abs(at_zero) > 1e-9 * std::max(scale, 1.0)) {
    r.error(f, "the torque at angle 0 is " + fmt(at_zero) + " N m; the table must pass through (0, 0) "
               "(use `neutral_deg` to shift the relaxed angle)");
    return false;
  }
  return true;
}

// `table_deg`: [[angle deg (from neutral), resisting torque N m], ...].
void read_torque_table(Reader& r, const Field& f, RestraintAxis& ax) {
  model::Table t;
  if (!read_table(r, f, t, false)) return;
  if (t.x.size() < 2) {
    r.error(f, "expected at least 2 points [[angle deg, torque N m], ...]");
    return;
  }
  for (double& x : t.x) x *= kRadPerDeg;
  if (!check_table(r, f, t)) return;
  ax.table = std::move(t);
  ax.stiffness = 0.0;
}

const Names kAxisKeys = {"stiffness", "table_deg", "neutral_deg", "limits_deg", "stop_stiffness",
                         "stop_cubic", "damping", "friction"};

// `stiffness` [N m/rad] or `damping` [N m s/rad]: a number, or a postural law {at_zero_torque,
// per_torque_held [1/rad or s/rad]} (out = its value at zero torque until it is evaluated).
bool read_postural_or_number(Reader& r, const Field& f, double& out, const PosturalKey& key, Posturals& postural) {
  if (!f.node.IsMap()) {
    const auto v = r.number(f, Limit::NonNegative);
    if (!v) return false;
    out = *v;
    postural.erase(key);
    return true;
  }
  r.check_keys(f, {"at_zero_torque", "per_torque_held"});
  const auto a = r.required(f, "at_zero_torque");
  const auto b = r.required(f, "per_torque_held");
  PosturalSite site{0.0, 0.0, r.site(f)};
  bool ok = a && b;
  if (a) ok = r.get(f, "at_zero_torque", site.at_zero_torque, Limit::NonNegative) && ok;
  if (b) ok = r.get(f, "per_torque_held", site.per_torque_held, Limit::NonNegative) && ok;
  if (!ok) return false;
  out = site.at_zero_torque;
  postural[key] = std::move(site);
  return true;
}

// Which axis of which restrained segment an axis map belongs to.
struct AxisOf {
  int segment = -1, axis = 0;
};

// One axis map: fields given replace those of `ax` (the built-in default when merging).
void read_axis(Reader& r, const Field& f, RestraintAxis& ax, double initial, AxisOf site, Pending& pending) {
  if (!r.expect_map(f)) return;
  r.check_keys(f, kAxisKeys);
  const auto k = r.optional(f, "stiffness");
  const auto t = r.optional(f, "table_deg");
  const PosturalKey stiffness_key{site.segment, site.axis, Quantity::Stiffness};
  if (k && t) r.error(t->key_mark, t->path, "give either `stiffness` or `table_deg`, not both");
  if (k && read_postural_or_number(r, *k, ax.stiffness, stiffness_key, pending.postural)) ax.table = model::Table{};
  if (t && !k) {
    read_torque_table(r, *t, ax);
    pending.postural.erase(stiffness_key);
  }
  if (const auto n = r.optional(f, "neutral_deg"))
    if (const auto v = read_neutral(r, *n, initial)) {
      ax.neutral = *v;
      if (std::isnan(*v))  // `hold`
        pending.holds.push_back({site.segment, site.axis, r.site(*n)});
    }
  if (const auto l = r.optional(f, "limits_deg")) read_limits(r, *l, ax);
  r.get(f, "stop_stiffness", ax.stop_stiffness, Limit::NonNegative);
  r.get(f, "stop_cubic", ax.stop_cubic, Limit::NonNegative);
  if (const auto c = r.optional(f, "damping"))
    read_postural_or_number(r, *c, ax.damping, {site.segment, site.axis, Quantity::Damping}, pending.postural);
  if (const auto fr = r.optional(f, "friction")) read_joint_friction(r, *fr, ax.friction);
}

// Item-level shorthands for every axis: damping, friction, neutral_deg (`initial`, `hold` or one
// number per axis).
void read_shorthands(Reader& r, const Field& item, JointRestraint& e, const Vec3& initial, Pending& pending) {
  const auto n = static_cast<std::size_t>(e.n_axes);
  double c = 0.0;
  if (r.get(item, "damping", c, Limit::NonNegative))
    for (std::size_t i = 0; i < n; ++i) {
      e.axis[i].damping = c;
      pending.postural.erase({e.segment, static_cast<int>(i), Quantity::Damping});
    }
  if (const auto f = r.optional(item, "friction"))
    for (std::size_t i = 0; i < n; ++i) read_joint_friction(r, *f, e.axis[i].friction);
  const auto nd = r.optional(item, "neutral_deg");
  if (!nd) return;
  if (is_word(*nd, "initial")) {
    for (std::size_t i = 0; i < n; ++i) e.axis[i].neutral = initial(static_cast<int>(i));
  } else if (is_word(*nd, "hold")) {
    for (std::size_t i = 0; i < n; ++i) {
      e.axis[i].neutral = kHoldPending;
      pending.holds.push_back({e.segment, static_cast<int>(i), r.site(*nd)});
    }
  } else if (const auto v = r.numbers(*nd, n)) {
    for (std::size_t i = 0; i < n; ++i) e.axis[i].neutral = (*v)[i] * kRadPerDeg;
  }
}

// `swing_stop`: {limit_deg: (0, 180) deg, stiffness: N m/rad, cubic: N m/rad^3}, a law > 0; or `none`.
// Swing-twist angles only: a restraint on the joint's coordinates has no swing.
void read_swing_stop(Reader& r, const Field& f, RestraintAngles angles, model::SwingStop& out) {
  if (angles != RestraintAngles::SwingTwist) {
    r.error(f, "`swing_stop` needs swing-twist angles (`angles: swing_twist`); this restraint measures other "
               "angles (Cardan or the joint's coordinates), whose limits are per axis");
    return;
  }
  if (is_word(f, "none")) {
    out = model::SwingStop{};
    return;
  }
  if (!r.expect_map(f)) return;
  const std::size_t errors_before = r.error_count();
  r.check_keys(f, {"limit_deg", "stiffness", "cubic"});
  if (r.error_count() > errors_before) return;  // a misspelt key: its error says it all
  model::SwingStop c;
  const auto l = r.required(f, "limit_deg");
  if (!l) return;
  const auto deg = r.number(*l, Limit::Positive);
  if (!deg) return;
  if (!(*deg < 180.0)) {
    r.error(*l, "the swing limit " + fmt(*deg) + " deg must be below 180 deg (the swing-twist singularity)");
    return;
  }
  c.limit = *deg * kRadPerDeg;
  bool ok = true;  // a key given must read; an absent one stays 0
  for (const auto& [key, value] : {std::pair{"stiffness", &c.stiffness}, std::pair{"cubic", &c.cubic}})
    if (r.optional(f, key)) ok = r.get(f, key, *value, Limit::NonNegative) && ok;
  if (!ok) return;
  if (!(c.stiffness > 0.0 || c.cubic > 0.0)) {
    r.error(f, "the swing stop needs a stop law: give `stiffness` (N m/rad) and/or `cubic` (N m/rad^3) > 0");
    return;
  }
  out = c;
}

// `angles`: swing_twist or cardan (any joint) or coordinates (bryant, revolute, universal).
std::optional<RestraintAngles> read_angles_mode(Reader& r, const Field& item, JointType joint) {
  const auto f = r.optional(item, "angles");
  if (!f) return std::nullopt;
  const auto name = r.choice(*f, {"swing_twist", "cardan", "coordinates"}, "angle decomposition");
  if (!name) return std::nullopt;
  if (*name == "swing_twist") return RestraintAngles::SwingTwist;
  if (*name == "cardan") return RestraintAngles::Cardan;
  if (joint == JointType::Bryant || joint == JointType::Revolute || joint == JointType::Universal)
    return RestraintAngles::Coordinates;
  r.error(*f, std::string("`coordinates` needs a bryant, revolute or universal joint; this joint is ") +
                  model::to_string(joint) + " (use swing_twist or cardan)");
  return std::nullopt;
}

// Limits need a stop law; reported at the item after merging.
void check_stops(Reader& r, const Field& item, const model::Model& m, const JointRestraint& e) {
  const JointType joint = m.segments[static_cast<std::size_t>(e.segment)].joint;
  for (int i = 0; i < e.n_axes; ++i) {
    const RestraintAxis& ax = e.axis[static_cast<std::size_t>(i)];
    if (!ax.has_limits() || ax.stop_stiffness > 0.0 || ax.stop_cubic > 0.0) continue;
    const char* name = model::restraint_axis_name(e.angles, joint, i);
    const auto f = r.optional(item, name);
    const Field at = f ? *f : item;
    r.error(at, std::string("`") + name + "` has `limits_deg` but no stop law: give `stop_stiffness` "
                "(N m/rad) and/or `stop_cubic` (N m/rad^3) > 0");
  }
}

std::vector<std::string> item_keys(RestraintAngles angles, JointType joint) {
  std::vector<std::string> keys = {"joint", "name", "angles", "replace", "damping", "friction", "neutral_deg",
                                   "swing_stop"};
  for (int i = 0; i < model::restraint_axis_count(angles, joint); ++i)
    keys.push_back(model::restraint_axis_name(angles, joint, i));
  return keys;
}

// The restraint an item writes into: the existing one of its joint (merge), or a new one.
JointRestraint* target(Reader& r, const Field& jf, model::Model& m, std::vector<Origin>& origins, int k,
                       bool builtin) {
  for (std::size_t i = 0; i < m.joint_restraints.size(); ++i) {
    if (m.joint_restraints[i].segment != k) continue;
    if (origins[i].builtin && !builtin) return &m.joint_restraints[i];
    r.error(jf, "joint \"" + m.segments[static_cast<std::size_t>(k)].joint_name +
                    "\" already has a restraint (defined at " + origins[i].at + ")");
    return nullptr;
  }
  JointRestraint e;
  e.segment = k;
  e.name = m.segments[static_cast<std::size_t>(k)].joint_name;
  m.joint_restraints.push_back(e);
  origins.push_back({builtin, r.file() + ":" + std::to_string(jf.mark.line + 1)});
  return &m.joint_restraints.back();
}

// `replace: true`: the item replaces the built-in default of its joint instead of modifying it.
bool read_replace(Reader& r, const Field& item) {
  bool v = false;
  r.get(item, "replace", v);
  return v;
}

void read_restraint(Reader& r, const Field& item, model::Model& m, std::vector<Origin>& origins, bool builtin,
                    Pending& pending) {
  if (!r.expect_map(item)) return;
  const auto jf = r.required(item, "joint");
  const auto k = jf ? read_joint_ref(r, *jf, m) : std::nullopt;
  if (!k) {
    r.check_keys(item, item_keys(RestraintAngles::SwingTwist, JointType::Ball));
    return;
  }
  const JointType joint = m.segments[static_cast<std::size_t>(*k)].joint;
  if (joint == JointType::Fixed) {
    r.error(*jf, "joint \"" + m.segments[static_cast<std::size_t>(*k)].joint_name +
                     "\" is fixed: there is no motion to restrain");
    return;
  }
  const auto mode = read_angles_mode(r, item, joint);
  JointRestraint* e = target(r, *jf, m, origins, *k, builtin);
  if (!e) return;
  if (read_replace(r, item) || (mode && *mode != e->angles)) {  // start from nothing instead of merging
    JointRestraint fresh;
    fresh.name = e->name;
    fresh.segment = e->segment;
    fresh.angles = mode.value_or(e->angles);
    *e = fresh;
    std::erase_if(pending.postural, [&](const auto& p) { return std::get<0>(p.first) == e->segment; });
  }
  e->n_axes = model::restraint_axis_count(e->angles, joint);
  r.check_keys(item, item_keys(e->angles, joint));
  r.get(item, "name", e->name);
  if (const auto c = r.optional(item, "swing_stop")) read_swing_stop(r, *c, e->angles, e->swing_stop);
  const Vec3 initial = initial_angles(m, *e);
  read_shorthands(r, item, *e, initial, pending);
  for (int i = 0; i < e->n_axes; ++i)
    if (const auto f = r.optional(item, model::restraint_axis_name(e->angles, joint, i)))
      read_axis(r, *f, e->axis[static_cast<std::size_t>(i)], initial(i), {e->segment, i}, pending);
  check_stops(r, item, m, *e);
}

void read_list(Reader& r, const Field& list, model::Model& m, std::vector<Origin>& origins, bool builtin,
               Pending& pending) {
  if (!r.expect_list(list)) return;
  for (const Field& item : r.items(list)) read_restraint(r, item, m, origins, builtin, pending);
}

// The built-in occupant's `joint_restraints` (unless `occupant.joint_restraints: none`).
void read_builtin_restraints(Reader& r, const Field& root, model::Model& m, std::vector<Origin>& origins,
                             Pending& pending) {
  const auto occ = r.optional(root, "occupant");
  if (!occ || !occ->node.IsMap()) return;
  if (const auto off = r.optional(*occ, "joint_restraints")) {
    if (!(off->node.IsScalar() && off->node.Scalar() == "none"))
      r.error(*off, "expected `none` (to drop the built-in occupant's joint restraints), found " +
                        describe(off->node) + "; modify single joints in the top-level `joint_restraints`");
    return;
  }
  const auto b = r.optional(*occ, "builtin");
  if (!b || !b->node.IsScalar()) return;
  const auto it = model::embedded_occupants().find(b->node.Scalar());
  if (it == model::embedded_occupants().end()) return;  // reported by the occupant reader
  Reader br = r.for_file("data/occupants/" + it->first + ".yaml");
  const YAML::Node doc = YAML::Load(it->second);  // parsed once before by read_builtin: valid YAML
  const Field broot{doc, "", doc.Mark()};
  if (const auto list = br.optional(broot, "joint_restraints")) read_list(br, *list, m, origins, true, pending);
}

// The relaxed offset x with E(x) = torque [N m] of an axis's elastic law E (stops aside), by
// bisection within +-180 deg (E is non-decreasing); nullopt when E does not reach `torque` there.
std::optional<double> elastic_offset_for(const RestraintAxis& ax, double torque) {
  RestraintAxis law = ax;
  law.neutral = 0.0;
  law.limit_lo = -std::numeric_limits<double>::infinity();
  law.limit_hi = std::numeric_limits<double>::infinity();
  const auto E = [&](double x) { return -forces::axis_elastic_torque(law, x); };
  if (std::abs(torque) < 1e-9) return 0.0;  // nothing to hold (e.g. a symmetric posture's lateral axis)
  double lo = -std::numbers::pi, hi = std::numbers::pi;
  if (torque < E(lo) || torque > E(hi)) return std::nullopt;
  for (int it = 0; it < 100 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (E(mid) < torque ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// |torque| with 3 significant digits, for messages.
std::string moment_text(double torque) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", std::abs(torque));
  return buf;
}

bool has_postural(const Posturals& postural, int segment, int axis) {
  return postural.count({segment, axis, Quantity::Stiffness}) + postural.count({segment, axis, Quantity::Damping}) > 0;
}

// The postural laws of (segment, axis), if any, evaluated at the gravity moment `held` [N m].
void apply_posturals(const Posturals& postural, int segment, int axis, double held, RestraintAxis& ax) {
  const auto value = [&](Quantity q, double& out) {
    const auto it = postural.find({segment, axis, q});
    if (it != postural.end()) out = it->second.at_zero_torque + it->second.per_torque_held * std::abs(held);
  };
  value(Quantity::Stiffness, ax.stiffness);
  value(Quantity::Damping, ax.damping);
}

// A postural law on a free joint (whose translations carry the gravity moment) is reported at it.
void report_free_joint_posturals(Reader& r, const Posturals& postural, int segment, const std::string& joint) {
  for (const auto& [key, site] : postural)
    if (std::get<0>(key) == segment)
      r.error(site.at, "a stiffness or damping that rises with the torque held "
                       "(`per_torque_held`) is not for a free joint (\"" + joint + "\")");
}

// `neutral_deg: hold`: the neutral angle at which the elastic law holds, in the initial posture,
// the gravity moment of everything the joint carries (forces::gravity_holding_torque):
// -E(a0 - neutral) = tau_hold, so neutral = a0 - E^-1(-tau_hold). The axis's postural laws, if
// any, are evaluated at |tau_hold| first (with or without `hold`).
void resolve_holds(Reader& r, model::Model& m, const Pending& pending) {
  if (pending.holds.empty() && pending.postural.empty()) return;
  model::Data d(m);
  const model::State s = model::initial_state(m);
  dynamics::vehicle_kinematics(m, s, d);
  dynamics::kinematics(m, s, d);
  for (JointRestraint& e : m.joint_restraints) {
    const auto is_pending = [](const RestraintAxis& ax) { return std::isnan(ax.neutral); };
    bool any = false;
    for (int i = 0; i < e.n_axes; ++i)
      any = any || is_pending(e.axis[static_cast<std::size_t>(i)]) || has_postural(pending.postural, e.segment, i);
    if (!any) continue;
    const model::Segment& seg = m.segments[static_cast<std::size_t>(e.segment)];
    const bool free_joint = seg.joint == JointType::Free;
    if (free_joint) report_free_joint_posturals(r, pending.postural, e.segment, seg.joint_name);
    const Vec3 tau = forces::gravity_holding_torque(m, d, e);
    const Vec3 a0 = initial_angles(m, e);
    for (int i = 0; i < e.n_axes; ++i) {
      RestraintAxis& ax = e.axis[static_cast<std::size_t>(i)];
      if (!free_joint) apply_posturals(pending.postural, e.segment, i, tau(i), ax);
      if (!is_pending(ax)) continue;
      const auto site = std::find_if(pending.holds.rbegin(), pending.holds.rend(), [&](const HoldSite& h) {
        return h.segment == e.segment && h.axis == i;
      });
      if (site == pending.holds.rend()) continue;  // NaN only comes from `hold` (numbers are finite)
      const std::string axis = model::restraint_axis_name(e.angles, seg.joint, i);
      ax.neutral = a0(i);  // a defined value even when reported
      if (free_joint) {
        r.error(site->at, "`neutral_deg: hold` is not for a free joint (\"" + seg.joint_name +
                              "\"): give an angle or `initial`");
        continue;
      }
      const auto x = elastic_offset_for(ax, -tau(i));
      if (!x) {
        r.error(site->at, "`neutral_deg: hold`: the elastic law of \"" + e.name + "\" " + axis +
                              " cannot hold the " + moment_text(tau(i)) + " N m gravity moment within "
                              "+-180 deg; give it a stiffness or table that reaches it, or use `initial`");
        continue;
      }
      ax.neutral = a0(i) - *x;
    }
  }
}

void check_unique_names(Reader& r, const Field& root, const model::Model& m) {
  for (std::size_t i = 0; i < m.joint_restraints.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (m.joint_restraints[i].name == m.joint_restraints[j].name)
        r.error(root, "two joint restraints are named \"" + m.joint_restraints[i].name +
                          "\"; give one a different `name` (channel names must be unique)");
}
}  // namespace

void read_joint_restraints(Reader& r, const Field& root, model::Model& m) {
  std::vector<Origin> origins;
  Pending pending;
  read_builtin_restraints(r, root, m, origins, pending);
  const auto list = r.optional(root, "joint_restraints");
  if (list) read_list(r, *list, m, origins, false, pending);
  check_unique_names(r, list ? *list : root, m);
  if (r.error_count() == 0) resolve_holds(r, m, pending);
}

}  // namespace occusim::scenario::detail
