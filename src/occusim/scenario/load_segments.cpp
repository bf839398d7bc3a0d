// `segments:` -> model segments: names and parents, joints, mass and inertia, shapes, initial state.
#include <Eigen/Eigenvalues>
#include <numbers>

#include "occusim/math/rotations.hpp"
#include "occusim/scenario/load_parts.hpp"
#include "occusim/scenario/names.hpp"
#include "occusim/math/units.hpp"

namespace occusim::scenario::detail {

namespace {
using model::JointType;

using units::kRadPerDeg;
const Names kJointNames = {"free", "ball", "bryant", "revolute", "universal", "fixed"};

std::string joint_name(JointType t) {
  static const char* names[] = {"free", "ball", "bryant", "revolute", "universal", "fixed"};
  return names[static_cast<int>(t)];
}

JointType joint_from_name(const std::string& s) {
  for (int i = 0; i < 6; ++i)
    if (joint_name(static_cast<JointType>(i)) == s) return static_cast<JointType>(i);
  return JointType::Fixed;
}

// Number of initial angles and of initial rates (the angular part, for free joints) per joint type.
std::size_t angle_count(JointType t) {
  switch (t) {
    case JointType::Revolute: return 1;
    case JointType::Universal: return 2;
    case JointType::Fixed: return 0;
    default: return 3;
  }
}

// n numbers; a plain number is accepted when n == 1.
std::optional<std::vector<double>> read_count(Reader& r, const Field& f, std::size_t n) {
  if (n != 1 || !f.node.IsScalar()) return r.numbers(f, n);
  const auto v = r.number(f);
  if (!v) return std::nullopt;
  return std::vector<double>{*v};
}

// Names of the items of a segment list, in order ("" where missing), with their marks.
using ListNames = std::vector<std::pair<std::string, YAML::Mark>>;
ListNames scan_names(const std::vector<Field>& items) {
  ListNames out;
  for (const Field& item : items) {
    const YAML::Node n = item.node.IsMap() ? item.node["name"] : YAML::Node();
    if (n.IsDefined() && n.IsScalar()) out.emplace_back(n.Scalar(), n.Mark());
    else out.emplace_back("", item.mark);
  }
  return out;
}

void read_name(Reader& r, const Field& f, const std::vector<SegmentSpec>& earlier, SegmentSpec& s) {
  const auto name = r.string(f);
  if (!name) return;
  s.seg.name = *name;
  s.defined_at = r.file() + ":" + std::to_string(f.mark.line + 1);
  if (name->empty()) r.error(f, "expected a non-empty segment name");
  else if (!is_valid_name(*name)) r.error(f, channel_name_error(*name));  // kept: references still resolve
  if (*name == "vehicle") r.error(f, "the name \"vehicle\" is reserved for the vehicle; choose another");
  for (const SegmentSpec& e : earlier) {
    if (e.seg.name != *name || name->empty()) continue;
    r.error(f, "duplicate segment name \"" + *name + "\"; first defined at " + e.defined_at);
    break;
  }
}

// Parent index (-1: the vehicle, also after an error). `i` is the item's index in `names`.
int resolve_parent(Reader& r, const Field& f, const SegmentSpec& self,
                   const std::vector<SegmentSpec>& earlier, const ListNames& names, std::size_t i) {
  const auto p = r.string(f);
  if (!p || *p == "vehicle") return -1;
  std::vector<std::string> known;
  for (std::size_t j = 0; j < earlier.size(); ++j) {
    if (earlier[j].seg.name == *p) return static_cast<int>(j);
    if (!earlier[j].seg.name.empty()) known.push_back(earlier[j].seg.name);
  }
  if (*p == self.seg.name) {
    r.error(f, "segment \"" + *p + "\" cannot be its own parent");
    return -1;
  }
  for (std::size_t k = i + 1; k < names.size(); ++k) {
    if (names[k].first != *p) continue;
    r.error(f, "segment \"" + *p + "\" is defined later (line " +
                   std::to_string(names[k].second.line + 1) +
                   "); parents must come before their children in the list");
    return -1;
  }
  const auto hint = suggest(*p, known);
  r.error(f, "unknown segment \"" + *p + "\"; " + (hint ? "did you mean \"" + *hint + "\"? " : "") +
                 "expected \"vehicle\"" + (known.empty() ? "" : " or one of: " + closest_names(*p, known)));
  return -1;
}

std::optional<Vec3> read_direction(Reader& r, const Field& f) {
  const auto v = r.vec3(f);
  if (!v) return std::nullopt;
  if (v->stableNorm() < 1e-12) {  // scaled: the plain norm of [1e308, 1e308, 0] overflows to inf
    r.error(f, "expected a non-zero direction, found [0, 0, 0]");
    return std::nullopt;
  }
  return v->stableNormalized();
}

// `axis` (revolute, universal) and `axis2` (universal), in parent and intermediate axes.
void read_axes(Reader& r, const Field& joint, model::Segment& seg) {
  const bool has1 = seg.joint == JointType::Revolute || seg.joint == JointType::Universal;
  const bool has2 = seg.joint == JointType::Universal;
  const std::string is = " (this joint is " + joint_name(seg.joint) + ")";
  if (const auto a = r.optional(joint, "axis")) {
    if (!has1) r.error(*a, "only revolute and universal joints have an `axis`" + is);
    else if (const auto v = read_direction(r, *a)) seg.axis1 = *v;
  }
  if (const auto a = r.optional(joint, "axis2")) {
    if (!has2) r.error(*a, "only universal joints have an `axis2`" + is);
    else if (const auto v = read_direction(r, *a)) seg.axis2 = *v;
    if (has2 && seg.axis1.cross(seg.axis2).norm() < 1e-6)
      r.error(*a, "`axis2` is parallel to `axis`; a universal joint needs two independent axes");
  }
}

// Returns false if the joint type could not be read (then the initial state is not read either).
bool read_joint(Reader& r, const Field& f, SegmentSpec& s) {
  if (!r.expect_map(f)) return false;
  r.check_keys(f, {"type", "name", "parent_point", "child_point", "axis", "axis2"});
  s.seg.joint_name = s.seg.name + "_joint";
  if (r.get(f, "name", s.seg.joint_name) && !is_valid_name(s.seg.joint_name))
    r.error(*r.optional(f, "name"), channel_name_error(s.seg.joint_name));  // kept, as a segment's name
  r.get(f, "parent_point", s.parent_point);
  Vec3 child_point = Vec3::Zero();
  if (r.get(f, "child_point", child_point)) s.seg.r = -child_point;  // G from O, segment axes
  const auto t = r.required(f, "type");
  const auto name = t ? r.choice(*t, kJointNames, "joint type") : std::nullopt;
  if (!name) return false;
  s.seg.joint = joint_from_name(*name);
  if (s.seg.joint == JointType::Free && s.seg.parent >= 0)
    r.error(*t, "a free joint must have the vehicle as parent; use ball, bryant or another joint type "
                "for a joint between segments");
  read_axes(r, f, s.seg);
  return true;
}

// Checks that a (symmetric) inertia matrix is one a rigid body can have.
bool check_inertia(Reader& r, const Field& f, const Mat3& I) {
  const double scale = I.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (std::abs(I(i, j) - I(j, i)) > 1e-9 * scale) {
        r.error(f, std::string("inertia matrix is not symmetric: row ") + std::to_string(i + 1) +
                       " column " + std::to_string(j + 1) + " is " + fmt(I(i, j)) + " but row " +
                       std::to_string(j + 1) + " column " + std::to_string(i + 1) + " is " + fmt(I(j, i)));
        return false;
      }
  const Vec3 m = Eigen::SelfAdjointEigenSolver<Mat3>(I, Eigen::EigenvaluesOnly).eigenvalues();  // ascending
  const std::string moments =
      std::string("(") + fmt(m[0]) + ", " + fmt(m[1]) + ", " + fmt(m[2]) + ") kg m^2";
  if (!(m[0] > 0.0)) {
    r.error(f, "inertia is not positive definite: principal moments " + moments + "; all must be > 0");
    return false;
  }
  if (m[2] > m[0] + m[1] + 1e-9 * m.sum()) {
    r.error(f, "principal moments " + moments + " violate the triangle inequality: the largest, " +
                   fmt(m[2]) + ", exceeds the sum of the other two, " + fmt(m[0] + m[1]) +
                   " (no rigid body has them)");
    return false;
  }
  return true;
}

// Principal moments [Ixx, Iyy, Izz] or a full 3x3 matrix, about G in segment axes.
std::optional<Mat3> read_inertia(Reader& r, const Field& f) {
  const bool list3 = f.node.IsSequence() && f.node.size() == 3;
  if (!list3) {
    r.error(f, "expected principal moments [Ixx, Iyy, Izz] or a 3x3 matrix [[..], [..], [..]] "
               "in kg m^2, found " + describe(f.node));
    return std::nullopt;
  }
  Mat3 I = Mat3::Zero();
  if (f.node[0].IsSequence()) {
    bool ok = true;
    const auto rows = r.items(f);
    for (int i = 0; i < 3; ++i) {
      const auto row = r.numbers(rows[i], 3);
      if (row) I.row(i) << (*row)[0], (*row)[1], (*row)[2];
      ok = ok && row.has_value();
    }
    if (!ok) return std::nullopt;
  } else {
    const auto d = r.vec3(f);
    if (!d) return std::nullopt;
    I = d->asDiagonal();
  }
  if (!check_inertia(r, f, I)) return std::nullopt;
  return I;
}

// Two positive semi-axes [ax, ay] of a shape key.
void read_ellipse(Reader& r, const Field& shape, std::string_view key, double& ax, double& ay) {
  const auto f = r.required(shape, key);
  const auto v = f ? r.numbers(*f, 2, Limit::Positive) : std::nullopt;
  if (v) ax = (*v)[0], ay = (*v)[1];
}

void read_shape(Reader& r, const Field& f, model::Shape& shape) {
  using Kind = model::Shape::Kind;
  if (!r.expect_map(f)) return;
  const auto t = r.required(f, "type");
  const auto type = t ? r.choice(*t, {"ellipsoid", "elliptic_cylinder", "elliptic_frustum"}, "shape type")
                      : std::nullopt;
  if (!type) return r.check_keys(f, {"type", "semi_axes", "length", "top", "bottom"});
  if (*type == "ellipsoid") {
    r.check_keys(f, {"type", "semi_axes"});
    shape.kind = Kind::Ellipsoid;
    if (const auto a = r.required(f, "semi_axes"))
      if (const auto v = r.vec3(*a, Limit::Positive)) shape.semi_axes = *v;
    return;
  }
  if (const auto l = r.required(f, "length"))
    if (const auto v = r.number(*l, Limit::Positive)) shape.length = *v;
  if (*type == "elliptic_cylinder") {
    r.check_keys(f, {"type", "length", "semi_axes"});
    shape.kind = Kind::EllipticCylinder;
    read_ellipse(r, f, "semi_axes", shape.ax_top, shape.ay_top);
    shape.ax_bottom = shape.ax_top, shape.ay_bottom = shape.ay_top;
  } else {
    r.check_keys(f, {"type", "length", "top", "bottom"});
    shape.kind = Kind::EllipticFrustum;
    read_ellipse(r, f, "top", shape.ax_top, shape.ay_top);
    read_ellipse(r, f, "bottom", shape.ax_bottom, shape.ay_bottom);
  }
}

// Reports `key` in `initial` if it does not apply to this joint type.
bool applies(Reader& r, const Field& initial, std::string_view key, bool ok, const std::string& why) {
  const auto f = r.optional(initial, key);
  if (f && !ok) r.error(*f, why);
  return f && ok;
}

void read_initial(Reader& r, const Field& f, SegmentSpec& s) {
  if (!r.expect_map(f)) return;
  r.check_keys(f, {"angles_deg", "angle_deg", "position", "velocity", "angular_velocity"});
  const JointType t = s.seg.joint;
  const std::string jt = " (this joint is " + joint_name(t) + ")";
  if (t == JointType::Fixed) {
    if (f.node.size() > 0) r.error(f, "a fixed joint has no initial state; remove `initial`");
    return;
  }
  const bool rev = t == JointType::Revolute;
  applies(r, f, rev ? "angles_deg" : "angle_deg", false,
          rev ? "a revolute joint takes a single `angle_deg`"
              : "`angle_deg` is for revolute joints; use `angles_deg`" + jt);
  if (const auto a = r.optional(f, rev ? "angle_deg" : "angles_deg"))
    if (const auto v = read_angles(r, *a, t)) s.angles_deg = *v;
  if (const auto w = r.optional(f, "angular_velocity"))
    if (const auto v = read_count(r, *w, angle_count(t))) s.rates = *v;
  const bool free = t == JointType::Free;
  if (applies(r, f, "position", free, "`position` applies only to free joints" + jt))
    r.get(f, "position", s.position);
  if (applies(r, f, "velocity", free, "`velocity` applies only to free joints" + jt))
    r.get(f, "velocity", s.velocity);
}

SegmentSpec read_segment(Reader& r, const Field& f, const std::vector<SegmentSpec>& earlier,
                         const ListNames& names, std::size_t i) {
  SegmentSpec s;
  if (!r.expect_map(f)) return s;
  r.check_keys(f, {"name", "parent", "joint", "mass", "inertia", "shape", "initial"});
  if (const auto n = r.required(f, "name")) read_name(r, *n, earlier, s);
  if (const auto p = r.required(f, "parent")) s.seg.parent = resolve_parent(r, *p, s, earlier, names, i);
  if (const auto m = r.required(f, "mass"))
    if (const auto v = r.number(*m, Limit::Positive)) s.seg.mass = *v;
  if (const auto in = r.required(f, "inertia"))
    if (const auto I = read_inertia(r, *in)) s.seg.inertia_G = *I;
  const auto joint = r.required(f, "joint");
  const bool joint_ok = joint && read_joint(r, *joint, s);
  if (const auto sh = r.optional(f, "shape")) read_shape(r, *sh, s.seg.shape);
  if (const auto in = r.optional(f, "initial"); in && joint_ok) read_initial(r, *in, s);
  return s;
}

Eigen::Vector4d quaternion_wxyz(const std::vector<double>& angles_deg) {
  Vec3 a = Vec3::Zero();
  if (angles_deg.size() == 3) a = Vec3(angles_deg[0], angles_deg[1], angles_deg[2]) * kRadPerDeg;
  Quat q(math::bryant_matrix(a));
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  return {q.w(), q.x(), q.y(), q.z()};
}

// The first n values of v (zeros where v is shorter), times `scale`.
VecX first_n(const std::vector<double>& v, std::size_t n, double scale) {
  VecX out = VecX::Zero(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < v.size() && i < n; ++i) out[static_cast<Eigen::Index>(i)] = v[i] * scale;
  return out;
}

// q0 per the layout of model.hpp (JointType): quaternions from the Bryant matrix of the angles.
VecX initial_q(const SegmentSpec& s) {
  const VecX angles = first_n(s.angles_deg, angle_count(s.seg.joint), kRadPerDeg);
  switch (s.seg.joint) {
    case JointType::Free: {
      VecX q(7);
      q << s.position, quaternion_wxyz(s.angles_deg);
      return q;
    }
    case JointType::Ball: return quaternion_wxyz(s.angles_deg);
    case JointType::Fixed: return VecX();
    default: return angles;
  }
}

VecX initial_u(const SegmentSpec& s) {
  const VecX rates = first_n(s.rates, angle_count(s.seg.joint), 1.0);
  if (s.seg.joint != JointType::Free) return rates;
  VecX u(6);
  u << s.velocity, rates;
  return u;
}
}  // namespace

std::optional<std::vector<double>> read_angles(Reader& r, const Field& f, model::JointType type) {
  if (type == JointType::Fixed) {
    r.error(f, "a fixed joint has no angles");
    return std::nullopt;
  }
  return read_count(r, f, angle_count(type));
}

void read_segments(Reader& r, const Field& list, std::vector<SegmentSpec>& specs) {
  if (!r.expect_list(list, 1)) return;
  const std::vector<Field> items = r.items(list);
  const ListNames names = scan_names(items);
  for (std::size_t i = 0; i < items.size(); ++i)
    specs.push_back(read_segment(r, items[i], specs, names, i));
}

std::vector<model::Segment> to_model_segments(const std::vector<SegmentSpec>& specs) {
  std::vector<model::Segment> out;
  for (const SegmentSpec& s : specs) {
    model::Segment seg = s.seg;
    const int p = seg.parent;
    seg.xi = p < 0 ? s.parent_point : Vec3(out[static_cast<std::size_t>(p)].r + s.parent_point);
    seg.q0 = initial_q(s);
    seg.u0 = initial_u(s);
    out.push_back(std::move(seg));
  }
  return out;
}

}  // namespace occusim::scenario::detail
