// `seat:` section of a scenario -> model::Model::seat (see model/seat.hpp, docs/seat.md).
//
//   seat:
//     surfaces:                                   # planes fixed in the vehicle, at least 1
//       - name: pan
//         point: [x, y, z]                        # a point of the plane, vehicle axes [m]
//         normal: [x, y, z]                       # outward (toward the occupant), normalized here
//         bounds: {axis: [x, y, z], half_widths: [a, b], centre: [x, y, z]}   # optional rectangle
//     springs:                                    # support sites, at least 1
//       - name: tail
//         segment: pelvis
//         point: [x, y, z]                        # segment axes, from its mass centre [m]
//         surface: pan
//         law: {stiffness: 1.8e4, damping: 360}   # or table, permanent_fraction (load_force_law.cpp)
//         friction: 0.4                           # or {mu: 0.4, v_slip: 0.01}; default none
//         stick_stiffness: 1.8e4                  # stick-slip friction [N/m]; default: the law's
//                                                 # initial stiffness; 0 = regularized (creeps)
//         stick_damping: 360                      # [N s/m]; default: the law's damping
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>

#include "occusim/scenario/load_parts.hpp"

namespace occusim::scenario::detail {

namespace {

// An in-plane axis may deviate from perpendicular to the normal by this much (rounded input).
constexpr double kAxisToleranceDeg = 0.1;


// A nonzero direction, returned normalized.
std::optional<Vec3> read_direction(Reader& r, const Field& f, const std::string& what) {
  const auto v = r.vec3(f);
  if (!v) return std::nullopt;
  if (v->stableNorm() > 1e-12) return v->stableNormalized();  // scaled: [1e308, 1e308, 0] overflows norm()
  r.error(f, what + " is zero; give a direction (any length, normalized on input)");
  return std::nullopt;
}

// bounds: {axis, half_widths, centre}: the rectangle; axis must lie in the plane.
void read_bounds(Reader& r, const Field& f, model::SeatSurface& s, bool have_normal) {
  if (!r.expect_map(f)) return;
  r.check_keys(f, {"axis", "half_widths", "centre", "edge_width"});
  s.bounded = true;
  s.centre_V = s.point_V;
  r.get(f, "centre", s.centre_V);
  if (const auto h = r.required(f, "half_widths"))
    if (const auto v = r.numbers(*h, 2, Limit::Positive)) {
      s.half_u = (*v)[0];
      s.half_v = (*v)[1];
      detail::read_edge_width(r, f, s.half_u, s.half_v, s.edge_width);
    }
  const auto a = r.required(f, "axis");
  if (!a) return;
  const auto u = read_direction(r, *a, "the bounds axis");
  if (!u || !have_normal) return;
  const double angle = std::acos(std::clamp(std::abs(u->dot(s.normal_V)), 0.0, 1.0)) * 180.0 / std::numbers::pi;
  if (angle < 90.0 - kAxisToleranceDeg) {
    r.error(*a, "the bounds axis must lie in the surface (perpendicular to `normal`, within " +
                    fmt(kAxisToleranceDeg) + " deg); it is " + fmt(std::round(angle * 100.0) / 100.0) + " deg from the normal");
    return;
  }
  s.axis_u_V = (*u - u->dot(s.normal_V) * s.normal_V).normalized();  // exactly in the plane
  s.axis_v_V = s.normal_V.cross(s.axis_u_V);
}

void read_surface(Reader& r, const Field& f, model::SeatSurface& s) {
  if (!r.expect_map(f)) return;
  r.check_keys(f, {"name", "point", "normal", "bounds"});
  if (const auto n = r.required(f, "name"))
    if (const auto v = read_channel_name(r, *n)) s.name = *v;
  if (const auto p = r.required(f, "point"))
    if (const auto v = r.vec3(*p)) s.point_V = *v;
  bool have_normal = false;
  if (const auto n = r.required(f, "normal"))
    if (const auto v = read_direction(r, *n, "the normal")) {
      s.normal_V = *v;
      have_normal = true;
    }
  if (const auto b = r.optional(f, "bounds")) read_bounds(r, *b, s, have_normal);
}

// A surface name -> index, with a "did you mean" error when unknown.
std::optional<int> read_surface_ref(Reader& r, const Field& f, const std::vector<model::SeatSurface>& surfaces) {
  const auto name = r.string(f);
  if (!name) return std::nullopt;
  std::vector<std::string> names;  // the valid ones (a bad name was reported and left empty)
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    if (surfaces[i].name == *name) return static_cast<int>(i);
    if (!surfaces[i].name.empty()) names.push_back(surfaces[i].name);
  }
  const auto hint = suggest(*name, names);
  r.error(f, "unknown seat surface \"" + *name + "\"; " + (hint ? "did you mean \"" + *hint + "\"? " : "") +
                 (names.empty() ? "no valid surface is defined" : "expected one of: " + closest_names(*name, names)));
  return std::nullopt;
}

// The law's stiffness near zero deflection [N/m]: linear, or the first table segment's slope.
double initial_stiffness(const model::ForceLaw& law) {
  return law.table.empty() ? law.stiffness : law.table.slope(law.table.x.front());
}

void read_spring(Reader& r, const Field& f, const model::Model& m, model::SeatSpring& sp) {
  if (!r.expect_map(f)) return;
  r.check_keys(f, {"name", "segment", "point", "surface", "law", "friction", "stick_stiffness", "stick_damping"});
  if (const auto n = r.required(f, "name"))
    if (const auto v = read_channel_name(r, *n)) sp.name = *v;
  if (const auto s = r.required(f, "segment"))
    if (const auto k = read_segment_ref(r, *s, m)) sp.segment = *k;
  if (const auto p = r.required(f, "point"))
    if (const auto v = r.vec3(*p)) sp.point_G = *v;
  if (const auto s = r.required(f, "surface"))
    if (const auto k = read_surface_ref(r, *s, m.seat.surfaces)) sp.surface = *k;
  if (const auto law = r.required(f, "law")) read_force_law(r, *law, sp.law);
  if (const auto fr = r.optional(f, "friction")) read_friction(r, *fr, sp.friction);
  // Defaults: the cushion as stiff and as damped in shear as in compression [E].
  sp.stick_stiffness = initial_stiffness(sp.law);
  sp.stick_damping = sp.law.damping;
  r.get(f, "stick_stiffness", sp.stick_stiffness, Limit::NonNegative);
  r.get(f, "stick_damping", sp.stick_damping, Limit::NonNegative);
}

// Surface and spring names share the channel prefix "seat.<name>.": each name once.
void check_unique(Reader& r, const Field& item, const std::string& name, std::map<std::string, std::string>& seen) {
  if (name.empty()) return;
  const auto [it, fresh] = seen.emplace(name, item.path);
  if (fresh) return;
  const auto key = r.optional(item, "name");
  r.error(key ? *key : item, "the name \"" + name + "\" is already used by " + it->second +
                                 " (seat surface and spring names must all differ)");
}

// A seat map {surfaces, springs} (a scenario's `seat:` or a built-in seat file's root).
void read_seat_map(Reader& r, const Field& seat, model::Model& m) {
  std::map<std::string, std::string> seen;
  if (const auto list = r.required(seat, "surfaces"); list && r.expect_list(*list, 1))
    for (const Field& item : r.items(*list)) {
      model::SeatSurface s;
      read_surface(r, item, s);
      check_unique(r, item, s.name, seen);
      m.seat.surfaces.push_back(s);
    }
  if (const auto list = r.required(seat, "springs"); list && r.expect_list(*list, 1))
    for (const Field& item : r.items(*list)) {
      model::SeatSpring sp;
      read_spring(r, item, m, sp);
      check_unique(r, item, sp.name, seen);
      m.seat.springs.push_back(sp);
    }
}

}  // namespace

void read_seat(Reader& r, const Field& root, model::Model& m) {
  const auto seat = r.optional(root, "seat");
  if (!seat || !r.expect_map(*seat)) return;
  if (const auto builtin = r.optional(*seat, "builtin")) {  // seat: {builtin: NAME}, data/seats/NAME.yaml
    for (const char* key : {"surfaces", "springs"})
      if (const auto other = r.optional(*seat, key))
        r.error(*other, "a built-in seat is taken whole from data/seats/" + builtin->node.as<std::string>("NAME") +
                            ".yaml; to change it, copy its `surfaces` and `springs` here and drop `builtin`");
    r.check_keys(*seat, {"builtin", "surfaces", "springs"});
    auto file = read_builtin_file(r, *builtin, model::embedded_seats(), "seat", "data/seats");
    if (!file) return;
    file->reader.check_keys(file->root(), {"name", "description", "surfaces", "springs"});
    read_seat_map(file->reader, file->root(), m);
    return;
  }
  r.check_keys(*seat, {"surfaces", "springs", "builtin"});
  read_seat_map(r, *seat, m);
}

}  // namespace occusim::scenario::detail
