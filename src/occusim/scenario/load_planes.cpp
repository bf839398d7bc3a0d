// `planes:` and `contacts:` sections of a scenario -> model::Model::contacts (planes and pairs)
// (see model/contact.hpp; every key is documented in docs/contact.md).
#include <algorithm>
#include <cmath>

#include "occusim/scenario/load_parts.hpp"

namespace occusim::scenario::detail {

void read_edge_width(Reader& r, const Field& bounds, double half_u, double half_v, double& out) {
  const auto f = r.optional(bounds, "edge_width");
  const auto w = f ? r.number(*f, Limit::NonNegative) : std::nullopt;
  if (!w) return;
  const double narrow = std::min(half_u, half_v);
  if (*w > narrow) {
    r.error(*f, "edge_width " + fmt(*w) + " m is wider than the smaller half-width " + fmt(narrow) +
                    " m; the edge band must fit in the panel (0 = sharp edges)");
    return;
  }
  out = *w;
}

namespace {

// The contact ellipsoid of each segment: the shape's default, then the YAML overrides.
using Ellipsoids = std::vector<std::optional<model::ContactEllipsoid>>;

Ellipsoids default_ellipsoids(const model::Model& m) {
  Ellipsoids out;
  for (const model::Segment& s : m.segments) out.push_back(model::default_contact_ellipsoid(s.shape));
  return out;
}

// `head: [a, b, c]` or `head: {semi_axes: [a, b, c], centre: [x, y, z]}` (segment axes, m).
void read_ellipsoid(Reader& r, const Field& f, std::optional<model::ContactEllipsoid>& out) {
  if (f.node.IsSequence()) {
    if (const auto v = r.vec3(f, Limit::Positive)) out = model::ContactEllipsoid{*v, Vec3::Zero()};
    return;
  }
  if (!r.expect_map(f)) return;
  r.check_keys(f, {"semi_axes", "centre"});
  const auto axes = r.required(f, "semi_axes");
  const auto v = axes ? r.vec3(*axes, Limit::Positive) : std::nullopt;
  Vec3 centre = Vec3::Zero();
  r.get(f, "centre", centre);
  if (v) out = model::ContactEllipsoid{*v, centre};
}

void read_ellipsoids(Reader& r, const Field& map, const model::Model& m, Ellipsoids& out) {
  if (!r.expect_map(map)) return;
  std::vector<std::string> names;
  for (const auto& s : m.segments) names.push_back(s.name);
  r.check_keys(map, names, "segment");
  for (std::size_t k = 0; k < names.size(); ++k)
    if (const auto f = r.optional(map, names[k])) read_ellipsoid(r, *f, out[k]);
}

// A name used in channel names: unique among `seen`, letters, digits, '_' and '-' only.
std::optional<std::string> read_name(Reader& r, const Field& item, std::vector<std::string>& seen,
                                     const char* what) {
  const auto f = r.required(item, "name");
  const auto name = f ? r.string(*f) : std::nullopt;
  if (!name) return std::nullopt;
  const bool valid = !name->empty() && name->find_first_not_of(
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") == std::string::npos;
  if (!valid) {
    r.error(*f, std::string("expected a ") + what + " name of letters, digits, '_' and '-' " +
                    "(it is part of channel names), found \"" + *name + "\"");
    return std::nullopt;
  }
  for (const std::string& s : seen)
    if (s == *name) {
      r.error(*f, std::string("duplicate ") + what + " name \"" + *name + "\"");
      return std::nullopt;
    }
  seen.push_back(*name);
  return name;
}

std::optional<Vec3> read_unit_vector(Reader& r, const Field& f, const char* what) {
  const auto v = r.vec3(f);
  if (!v) return std::nullopt;
  if (!(v->stableNorm() > 1e-12)) {  // scaled: the plain norm of [1e308, 1e308, 0] overflows to inf
    r.error(f, std::string("expected a non-zero ") + what + ", found [0, 0, 0]");
    return std::nullopt;
  }
  return v->stableNormalized();
}

// A segment that must have a contact ellipsoid.
std::optional<int> read_contact_segment(Reader& r, const Field& f, const model::Model& m,
                                        const Ellipsoids& ell) {
  const auto k = read_segment_ref(r, f, m);
  if (!k) return std::nullopt;
  if (!ell[*k]) {
    r.error(f, "segment \"" + m.segments[*k].name + "\" has no contact shape; give it an ellipsoid in "
               "contacts.ellipsoids");
    return std::nullopt;
  }
  return k;
}

// `bounds: {axis: [x, y, z], half_widths: [hu, hv], centre: [x, y, z], edge_width: w}`: a rectangle
// in the plane, centred at `centre` (default `point`; projected onto the plane), edges faded over w.
void read_bounds(Reader& r, const Field& f, model::ContactPlane& p) {
  if (!r.expect_map(f)) return;
  r.check_keys(f, {"axis", "half_widths", "centre", "edge_width"});
  Vec3 centre = p.point_V;
  r.get(f, "centre", centre);
  const auto a = r.required(f, "axis");
  const auto h = r.required(f, "half_widths");
  const auto u = a ? read_unit_vector(r, *a, "direction") : std::nullopt;
  const auto hw = h ? r.numbers(*h, 2, Limit::Positive) : std::nullopt;
  const double sin_tenth_degree = 1.745e-3;  // the axis may leave the plane by 0.1 deg at most
  if (u && std::abs(u->dot(p.normal_V)) > sin_tenth_degree) {
    r.error(*a, "the rectangle axis must lie in the plane (perpendicular to `normal`, within 0.1 deg); "
                "axis . normal = " + fmt(u->dot(p.normal_V)));
    return;
  }
  if (!u || !hw) return;
  p.bounded = true;
  p.centre_V = centre - (centre - p.point_V).dot(p.normal_V) * p.normal_V;
  p.axis_u_V = (*u - u->dot(p.normal_V) * p.normal_V).normalized();
  p.axis_v_V = p.normal_V.cross(p.axis_u_V);
  p.half_u = (*hw)[0];
  p.half_v = (*hw)[1];
  detail::read_edge_width(r, f, p.half_u, p.half_v, p.edge_width);
}

// `intrusion: {table: [[t, s], ...], direction: [x, y, z], time_unit: s|ms, unit: m|mm}`.
void read_intrusion(Reader& r, const Field& f, model::ContactPlane& p) {
  if (!r.expect_map(f)) return;
  r.check_keys(f, {"table", "direction", "time_unit", "unit"});
  double t_scale = 1.0, s_scale = 1.0;
  if (const auto u = r.optional(f, "time_unit"))
    if (const auto c = r.choice(*u, {"s", "ms"}, "time unit")) t_scale = *c == "ms" ? 1e-3 : 1.0;
  if (const auto u = r.optional(f, "unit"))
    if (const auto c = r.choice(*u, {"m", "mm"}, "length unit")) s_scale = *c == "mm" ? 1e-3 : 1.0;
  p.intrusion_dir_V = p.normal_V;
  if (const auto d = r.optional(f, "direction"))
    if (const auto v = read_unit_vector(r, *d, "direction")) p.intrusion_dir_V = *v;
  const auto t = r.required(f, "table");
  model::Table table;
  if (!t || !read_table(r, *t, table)) return;
  for (double& x : table.x) x *= t_scale;
  for (double& y : table.y) y *= s_scale;
  p.intrusion = table;
}

struct LawDefaults {
  std::optional<model::ForceLaw> law;
  model::Friction friction;
};

// One item of a plane's `segments`: a name or {segment: name, law: {...}, friction: ...}.
// Returns false if it has no force law of its own and the plane gives none.
bool read_plane_segment(Reader& r, const Field& item, const model::Model& m, const Ellipsoids& ell,
                        const LawDefaults& def, model::ContactPlane& p) {
  // (Never assign a Field: YAML::Node's assignment overwrites the node in the document.)
  const bool is_map = item.node.IsMap();
  if (is_map) r.check_keys(item, {"segment", "law", "friction"});
  const std::optional<Field> seg = is_map ? r.required(item, "segment") : std::optional<Field>(item);
  model::PlaneSegment ps;
  std::optional<model::ForceLaw> law = def.law;
  ps.friction = def.friction;
  if (is_map) {
    if (const auto f = r.optional(item, "law")) {
      law.emplace();
      if (!read_force_law(r, *f, *law)) law.reset();
    }
    if (const auto f = r.optional(item, "friction")) read_friction(r, *f, ps.friction);
  }
  const bool law_missing = !law && !(is_map && r.optional(item, "law"));
  const auto k = seg ? read_contact_segment(r, *seg, m, ell) : std::nullopt;
  if (!k) return !law_missing;
  for (const model::PlaneSegment& other : p.segments)
    if (other.segment == *k) {
      r.error(*seg, "segment \"" + m.segments[*k].name + "\" is listed twice");
      return !law_missing;
    }
  if (!law) return !law_missing;
  ps.segment = *k;
  ps.ellipsoid = *ell[*k];
  ps.law = *law;
  p.segments.push_back(ps);
  return true;
}

void read_plane_segments(Reader& r, const Field& item, const model::Model& m, const Ellipsoids& ell,
                         const LawDefaults& def, model::ContactPlane& p) {
  const auto list = r.optional(item, "segments");
  if (list) {
    if (!r.expect_list(*list, 1)) return;
    bool laws = true;
    for (const Field& f : r.items(*list)) laws = read_plane_segment(r, f, m, ell, def, p) && laws;
    if (!laws) r.error(item, "missing `law` (the force law of the segments that do not give their own)");
    return;
  }
  if (!def.law) return r.error(item, "missing `law` (force law: {stiffness: N/m, ...})");
  for (std::size_t k = 0; k < m.segments.size(); ++k) {  // default: every segment with an ellipsoid
    if (!ell[k]) continue;
    model::PlaneSegment ps;
    ps.segment = static_cast<int>(k);
    ps.ellipsoid = *ell[k];
    ps.law = *def.law;
    ps.friction = def.friction;
    p.segments.push_back(ps);
  }
}

void read_plane(Reader& r, const Field& item, model::Model& m, const Ellipsoids& ell,
                std::vector<std::string>& names) {
  if (!r.expect_map(item)) return;
  const std::size_t errors = r.error_count();
  r.check_keys(item, {"name", "point", "normal", "bounds", "law", "friction", "segments", "intrusion"});
  model::ContactPlane p;
  if (const auto name = read_name(r, item, names, "plane")) p.name = *name;
  if (const auto f = r.required(item, "point"))
    if (const auto v = r.vec3(*f)) p.point_V = *v;
  const auto n = r.required(item, "normal");
  const auto normal = n ? read_unit_vector(r, *n, "normal") : std::nullopt;
  if (normal) p.normal_V = *normal;
  if (const auto f = r.optional(item, "bounds"); f && normal) read_bounds(r, *f, p);
  if (const auto f = r.optional(item, "intrusion"); f && normal) read_intrusion(r, *f, p);
  LawDefaults def;
  if (const auto f = r.optional(item, "law")) {
    def.law.emplace();
    read_force_law(r, *f, *def.law);  // after a mistake the plane is dropped anyway
  }
  if (const auto f = r.optional(item, "friction")) read_friction(r, *f, def.friction);
  read_plane_segments(r, item, m, ell, def, p);
  if (r.error_count() == errors) m.contacts.planes.push_back(std::move(p));
}

// `{name, segments: [a, b], law: {...}, friction: ...}`.
void read_pair(Reader& r, const Field& item, model::Model& m, const Ellipsoids& ell,
               std::vector<std::string>& names) {
  if (!r.expect_map(item)) return;
  const std::size_t errors = r.error_count();
  r.check_keys(item, {"name", "segments", "law", "friction"});
  model::ContactPair c;
  if (const auto name = read_name(r, item, names, "contact")) c.name = *name;
  if (const auto list = r.required(item, "segments")) {
    if (r.expect_list(*list, 2) && list->node.size() != 2)
      r.error(*list, "expected a list of 2 segment names, found " + describe(list->node));
    const auto items = r.items(*list);
    for (std::size_t i = 0; i < 2 && items.size() == 2; ++i)
      if (const auto k = read_contact_segment(r, items[i], m, ell)) {
        c.segment[i] = *k;
        c.ellipsoid[i] = *ell[*k];
      }
    if (c.segment[0] >= 0 && c.segment[0] == c.segment[1])
      r.error(items[1], "a contact pair needs two different segments; \"" + m.segments[c.segment[0]].name +
                            "\" is given twice");
  }
  if (const auto f = r.required(item, "law")) read_force_law(r, *f, c.law);
  if (const auto f = r.optional(item, "friction")) read_friction(r, *f, c.friction);
  if (r.error_count() == errors) m.contacts.pairs.push_back(std::move(c));
}

}  // namespace

void read_contacts(Reader& r, const Field& root, model::Model& m) {
  Ellipsoids ell = default_ellipsoids(m);
  const auto c = r.optional(root, "contacts");
  const bool long_form = c && c->node.IsMap();  // {ellipsoids: {...}, pairs: [...]}, else a list of pairs
  if (long_form) {
    r.check_keys(*c, {"ellipsoids", "pairs"});
    if (const auto e = r.optional(*c, "ellipsoids")) read_ellipsoids(r, *e, m, ell);
  }
  const std::optional<Field> pairs = long_form ? r.optional(*c, "pairs") : c;
  std::vector<std::string> names;
  if (const auto planes = r.optional(root, "planes"); planes && r.expect_list(*planes))
    for (const Field& item : r.items(*planes)) read_plane(r, item, m, ell, names);
  names.clear();
  if (pairs && r.expect_list(*pairs))
    for (const Field& item : r.items(*pairs)) read_pair(r, item, m, ell, names);
}

}  // namespace occusim::scenario::detail
