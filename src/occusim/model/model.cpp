#include "occusim/model/model.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace occusim::model {

const char* to_string(JointType t) {
  switch (t) {
    case JointType::Free: return "free";
    case JointType::Ball: return "ball";
    case JointType::Bryant: return "bryant";
    case JointType::Revolute: return "revolute";
    case JointType::Universal: return "universal";
    case JointType::Fixed: return "fixed";
  }
  return "?";
}

int joint_nq(JointType t) {
  switch (t) {
    case JointType::Free: return 7;
    case JointType::Ball: return 4;
    case JointType::Bryant: return 3;
    case JointType::Revolute: return 1;
    case JointType::Universal: return 2;
    case JointType::Fixed: return 0;
  }
  return 0;
}

int joint_nv(JointType t) {
  switch (t) {
    case JointType::Free: return 6;
    case JointType::Ball: return 3;
    case JointType::Bryant: return 3;
    case JointType::Revolute: return 1;
    case JointType::Universal: return 2;
    case JointType::Fixed: return 0;
  }
  return 0;
}

int Model::find_segment(const std::string& name) const {
  for (std::size_t i = 0; i < segments.size(); ++i)
    if (segments[i].name == name) return static_cast<int>(i);
  return -1;
}

double Model::total_mass() const {
  double m = 0.0;
  for (const auto& s : segments) m += s.mass;
  return m;
}

namespace {

[[noreturn]] void fail(const Segment& s, const std::string& what) {
  throw std::invalid_argument("segment \"" + s.name + "\": " + what);
}

void check_inertia(const Segment& s) {
  const Mat3& I = s.inertia_G;
  if (!I.allFinite()) fail(s, "inertia is not finite");
  if ((I - I.transpose()).norm() > 1e-12 * (1.0 + I.norm())) fail(s, "inertia is not symmetric");
  const Vec3 p = Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues();
  if (p.minCoeff() <= 0.0) fail(s, "inertia is not positive definite");
  const double slack = 1e-9 * p.sum();
  if (p[2] > p[0] + p[1] + slack) fail(s, "principal moments violate the triangle inequality");
}

void check_segment(const Model& m, std::size_t k) {
  const Segment& s = m.segments[k];
  if (s.parent < -1 || s.parent >= static_cast<int>(k))
    fail(s, "parent must be the vehicle (-1) or an earlier segment");
  if (!(s.mass > 0.0) || !std::isfinite(s.mass)) fail(s, "mass must be positive and finite");
  check_inertia(s);
  if (!s.xi.allFinite() || !s.r.allFinite()) fail(s, "joint location is not finite");
  if (s.joint == JointType::Free && s.parent != -1) fail(s, "a free joint must hang on the vehicle");
  if (s.joint == JointType::Revolute || s.joint == JointType::Universal)
    if (!(s.axis1.norm() > 0.0)) fail(s, "joint axis is zero");
  if (s.joint == JointType::Universal && !(s.axis2.norm() > 0.0)) fail(s, "second joint axis is zero");
}

// Default q0: identity quaternions, zero angles; u0 zero.
void fill_initial_state(Segment& s) {
  if (s.q0.size() == 0) {
    s.q0 = VecX::Zero(s.nq);
    if (s.joint == JointType::Free) s.q0[3] = 1.0;
    if (s.joint == JointType::Ball) s.q0[0] = 1.0;
  }
  if (s.u0.size() == 0) s.u0 = VecX::Zero(s.nv);
  if (s.q0.size() != s.nq || s.u0.size() != s.nv)
    fail(s, "initial state has the wrong size for a " + std::string(to_string(s.joint)) + " joint");
}

void collect_breakpoints(Model& m) {
  std::set<double> times;
  for (const Table* group : {m.vehicle.linear, m.vehicle.angular})
    for (int i = 0; i < 3; ++i)
      for (double t : group[i].x) times.insert(t);
  m.breakpoints.assign(times.begin(), times.end());
}

}  // namespace

// Each type registers its channels (model/element_types.hpp order); they are marked as its own.
void finalize_elements(Model& m) {
  m.element_channels.clear();
  m.nw = 0;
  const auto mark = [&m](std::size_t first, ElementKind kind) {
    for (std::size_t i = first; i < m.element_channels.size(); ++i) m.element_channels[i].kind = kind;
  };
#define OCCUSIM_REGISTER(name, Storage, section, second, hint) \
  {                                                            \
    const std::size_t first = m.element_channels.size();       \
    register_##name(m);                                        \
    mark(first, ElementKind::name);                            \
  }
  OCCUSIM_FORCE_ELEMENTS(OCCUSIM_REGISTER)
#undef OCCUSIM_REGISTER
}

Model build(Model m) {
  if (m.segments.empty()) throw std::invalid_argument("the model has no segments");
  std::set<std::string> names;
  int q = 0, v = 0;
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    Segment& s = m.segments[k];
    if (!names.insert(s.name).second) fail(s, "duplicate segment name");
    check_segment(m, k);
    if (s.joint_name.empty()) s.joint_name = s.name + "_joint";
    s.axis1.normalize();
    s.axis2.normalize();
    s.nq = joint_nq(s.joint);
    s.nv = joint_nv(s.joint);
    s.q_index = q;
    s.v_index = v;
    q += s.nq;
    v += s.nv;
    s.chain = s.parent < 0 ? std::vector<int>{} : m.segments[s.parent].chain;
    s.chain.push_back(static_cast<int>(k));
    s.support = s.parent < 0 ? std::vector<int>{} : m.segments[s.parent].support;
    for (int i = 0; i < s.nv; ++i) s.support.push_back(s.v_index + i);
    fill_initial_state(s);
  }
  m.nq = q;
  m.nv = v;
  m.speed_parent.assign(v, -1);
  m.speed_segment.assign(v, -1);
  for (const Segment& s : m.segments) {
    if (s.nv == 0) continue;
    for (int i = 0; i < s.nv; ++i) m.speed_segment[s.v_index + i] = static_cast<int>(&s - m.segments.data());
    const int before = static_cast<int>(s.support.size()) - s.nv;  // chain speeds before this joint
    m.speed_parent[s.v_index] = before > 0 ? s.support[before - 1] : -1;
    for (int i = 1; i < s.nv; ++i) m.speed_parent[s.v_index + i] = s.v_index + i - 1;
  }
  if (!m.gravity_I.allFinite()) throw std::invalid_argument("gravity is not finite");
  collect_breakpoints(m);
  finalize_elements(m);
  return m;
}

}  // namespace occusim::model
