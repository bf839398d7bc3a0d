// Intrusion planes and segment-to-segment contact (forces/contact_*.cpp, scenario/load_planes.cpp):
// loads at one state against hand-computed values, Newton's third law, no allocation, the YAML
// section. Dynamic checks (restitution, energy, moving planes) are in
// tests/validation/contact_validation_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "../support/scenario_errors.hpp"
#include "../support/alloc_counter.hpp"
#include "../support/small_models.hpp"
#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/dynamics/kinematics.hpp"
#include "occusim/forces/elements.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/math/units.hpp"

namespace occusim {
namespace {

using units::kPi;

// A free body (G = O) at p_V with orientation q_VK, velocity v_V and angular velocity w_K.
model::Segment free_body(const std::string& name, const Vec3& p_V, const Quat& q_VK = Quat::Identity(),
                         const Vec3& v_V = Vec3::Zero(), const Vec3& w_K = Vec3::Zero()) {
  model::Segment s;
  s.name = name;
  s.joint = model::JointType::Free;
  s.mass = 2.0;
  s.inertia_G = Vec3(0.01, 0.012, 0.008).asDiagonal();
  s.q0 = VecX(7);
  s.q0 << p_V, q_VK.w(), q_VK.x(), q_VK.y(), q_VK.z();
  s.u0 = VecX(6);
  s.u0 << v_V, w_K;
  return s;
}

model::Model bodies(std::vector<model::Segment> segs) {
  model::Model spec;
  spec.gravity_I.setZero();
  spec.segments = std::move(segs);
  return model::build(spec);
}

model::ContactPlane floor_plane(double z, const std::vector<model::PlaneSegment>& segs) {
  model::ContactPlane p;
  p.name = "floor";
  p.point_V = Vec3(0, 0, z);
  p.normal_V = -Vec3::UnitZ();
  p.segments = segs;
  return p;
}

using test::plane_segment;

// Kinematics and all force elements at state s.
void evaluate_elements(const model::Model& m, const model::State& s, model::Data& d) {
  test::kinematics_at(m, s, d);
  dynamics::clear_loads(d);
  forces::apply_elements(m, s, d);
}

TEST(Contact, DefaultEllipsoidOfEachShape) {
  model::Shape s;
  EXPECT_FALSE(model::default_contact_ellipsoid(s).has_value());
  s.kind = model::Shape::Kind::Ellipsoid;
  s.semi_axes = Vec3(0.1, 0.08, 0.14);
  EXPECT_EQ(model::default_contact_ellipsoid(s)->semi_axes, Vec3(0.1, 0.08, 0.14));
  s.kind = model::Shape::Kind::EllipticCylinder;  // as read from YAML: both ends the same ellipse
  s.ax_top = s.ax_bottom = 0.12;
  s.ay_top = s.ay_bottom = 0.17;
  s.length = 0.22;
  EXPECT_EQ(model::default_contact_ellipsoid(s)->semi_axes, Vec3(0.12, 0.17, 0.11));
  s.kind = model::Shape::Kind::EllipticFrustum;
  s.length = 0.4;
  s.ax_top = 0.08, s.ay_top = 0.07, s.ax_bottom = 0.05, s.ay_bottom = 0.09;
  EXPECT_EQ(model::default_contact_ellipsoid(s)->semi_axes, Vec3(0.08, 0.09, 0.2));
}

TEST(Contact, PlaneNormalForceAndMomentHandValues) {
  // Semi-axes (0.1, 0.08, 0.15) turned 30 deg about y at the origin, floor z = 0.13 (normal -z):
  // deepest point (0.03888568855239, 0, 0.13919410907075), depth 0.00919410907075
  // (see EllipsoidGeometry.PlaneTiltedEllipsoidHandValues); contact point below it on the floor.
  const Quat q(Eigen::AngleAxisd(kPi / 6, Vec3::UnitY()));
  const Vec3 v(0.5, -0.2, 1.0), w_K(0.3, -2.0, 1.0);
  model::Model m = bodies({free_body("b", Vec3::Zero(), q, v, w_K)});
  const double k = 1e5, c = 200.0;
  m.contacts.planes = {floor_plane(0.13, {plane_segment(0, {0.1, 0.08, 0.15}, k, c)})};
  model::finalize_elements(m);
  const model::State s = model::initial_state(m);
  model::Data d(m);
  evaluate_elements(m, s, d);
  const Vec3 p_deep(0.03888568855239, 0, 0.13919410907075), p_c(0.03888568855239, 0, 0.13);
  const double depth = 0.13919410907075 - 0.13;
  // Penetration rate: the deepest body point's speed along +z (into the floor).
  const Vec3 w_I = q.toRotationMatrix() * w_K;
  const double rate = (v + w_I.cross(p_deep)).z();
  const double N = k * depth + c * rate;
  ASSERT_GT(N, 0.0);
  EXPECT_TRUE(d.seg[0].F.isApprox(Vec3(0, 0, -N), 1e-11)) << d.seg[0].F.transpose();
  EXPECT_TRUE(d.seg[0].M.isApprox(p_c.cross(Vec3(0, 0, -N)), 1e-10)) << d.seg[0].M.transpose();
  const int o = m.contacts.planes[0].channel_offset;
  EXPECT_NEAR(d.element_out[o + 0], 0.0, 1e-12);  // plane.floor.force.veh.x
  EXPECT_NEAR(d.element_out[o + 2], -N, 1e-9);    // plane.floor.force.veh.z
  EXPECT_NEAR(d.element_out[o + 3], depth, 1e-13);
  EXPECT_NEAR(d.element_out[o + 4], N, 1e-9);
  EXPECT_EQ(d.element_out[o + 5], 0.0);
}

TEST(Contact, FrictionOpposesSlidingRelativeToTheMovingPlane) {
  // Sphere r = 0.1 at rest, floor z = 0.09: depth 0.01, N = 1e4 * 0.01 = 100 N. The floor slides
  // along +x at 2 m/s (intrusion table), so the body slides at -2 m/s relative to it: friction
  // +mu N x = (40, 0, 0) N at the contact point (0, 0, 0.09): moment (0, 0.09 * 40, 0).
  model::Model m = bodies({free_body("b", Vec3::Zero())});
  auto plane = floor_plane(0.09, {plane_segment(0, Vec3::Constant(0.1), 1e4, 0.0, 0.4)});
  plane.intrusion.x = {0.0, 1.0};
  plane.intrusion.y = {0.0, 2.0};
  plane.intrusion_dir_V = Vec3::UnitX();
  m.contacts.planes = {plane};
  model::finalize_elements(m);
  model::State s = model::initial_state(m);
  s.t = 0.5;
  model::Data d(m);
  evaluate_elements(m, s, d);
  EXPECT_TRUE(d.seg[0].F.isApprox(Vec3(40, 0, -100), 1e-12)) << d.seg[0].F.transpose();
  EXPECT_TRUE(d.seg[0].M.isApprox(Vec3(0, 3.6, 0), 1e-12)) << d.seg[0].M.transpose();
  EXPECT_NEAR(d.element_out[m.contacts.planes[0].segments[0].channel_offset + 2], 40.0, 1e-12);
  // Below v_slip (0.01 m/s) the friction is linear in the sliding speed: 0.004 m/s -> 0.4 of 40 N.
  m.contacts.planes[0].intrusion.y = {0.0, 0.004};
  evaluate_elements(m, s, d);
  EXPECT_NEAR(d.seg[0].F.x(), 16.0, 1e-10);
}

TEST(Contact, BoundedPlaneActsOnlyInsideItsRectangle) {
  // Sphere r = 0.1 at the origin into a panel z = 0.09 (contact point (0, 0, 0.09)); rectangle
  // axes u = x (half-width 0.2), v = n x u = -y (half-width 0.1), centred at centre_V.
  model::Model m = bodies({free_body("b", Vec3::Zero())});
  auto plane = floor_plane(0.09, {plane_segment(0, Vec3::Constant(0.1), 1e4)});
  plane.bounded = true;
  plane.axis_u_V = Vec3::UnitX();
  plane.axis_v_V = plane.normal_V.cross(plane.axis_u_V);
  plane.half_u = 0.2;
  plane.half_v = 0.1;
  m.contacts.planes = {plane};
  model::finalize_elements(m);
  const model::State s = model::initial_state(m);
  model::Data d(m);
  const auto force_with_centre = [&](const Vec3& centre) {
    m.contacts.planes[0].centre_V = centre;
    evaluate_elements(m, s, d);
    return d.seg[0].F.z();
  };
  EXPECT_NEAR(force_with_centre({0.0, 0.0, 0.09}), -100.0, 1e-9);
  EXPECT_NEAR(force_with_centre({0.19, 0.0, 0.09}), -100.0, 1e-9);
  EXPECT_EQ(force_with_centre({0.21, 0.0, 0.09}), 0.0);
  EXPECT_EQ(force_with_centre({-0.21, 0.0, 0.09}), 0.0);
  EXPECT_NEAR(force_with_centre({0.0, 0.09, 0.09}), -100.0, 1e-9);
  EXPECT_EQ(force_with_centre({0.0, 0.11, 0.09}), 0.0);
  EXPECT_EQ(force_with_centre({0.0, -0.11, 0.09}), 0.0);
  EXPECT_EQ(d.element_out[m.contacts.planes[0].segments[0].channel_offset + 1], 0.0);
}

TEST(Contact, HysteresisStateAndUnloadingForce) {
  // Linear k = 1e4 N/m, permanent fraction 0.5. Sphere r = 0.1 moving into the floor at 0.3 m/s.
  model::Model m = bodies({free_body("b", Vec3::Zero(), Quat::Identity(), Vec3(0, 0, 0.3))});
  auto ps = plane_segment(0, Vec3::Constant(0.1), 1e4);
  ps.law.permanent_fraction = 0.5;
  m.contacts.planes = {floor_plane(0.09, {ps})};
  model::finalize_elements(m);
  ASSERT_EQ(m.nw, 1);
  const int w = m.contacts.planes[0].segments[0].state;
  model::State s = model::initial_state(m);
  model::Data d(m);
  s.w[w] = 0.005;  // loading past d_max: d_max follows the depth (rate 0.3 m/s), F = k d = 100 N
  evaluate_elements(m, s, d);
  EXPECT_NEAR(d.wdot[w], 0.3, 1e-12);
  EXPECT_NEAR(d.seg[0].F.z(), -100.0, 1e-9);
  s.w[w] = 0.02;  // below d_max = 0.02 (d_perm = 0.01): F = k d_max (d - d_perm) / (d_max - d_perm) = 0
  evaluate_elements(m, s, d);
  EXPECT_EQ(d.wdot[w], 0.0);
  EXPECT_NEAR(d.seg[0].F.z(), 0.0, 1e-9);
  m.contacts.planes[0].point_V.z() = 0.085;  // d = 0.015: F = 200 * 0.005 / 0.01 = 100 N
  evaluate_elements(m, s, d);
  EXPECT_NEAR(d.seg[0].F.z(), -100.0, 1e-9);
}

// Two overlapping free ellipsoids at random poses and velocities, with damping and friction.
model::Model random_pair(std::mt19937& rng) {
  std::uniform_real_distribution<double> any(-1, 1);
  const auto rq = [&] { return Quat(Eigen::Vector4d(any(rng), any(rng), any(rng), any(rng)).normalized()); };
  const auto rv = [&] { return Vec3(any(rng), any(rng), any(rng)); };
  model::Model m = bodies({free_body("a", Vec3::Zero(), rq(), rv(), 3 * rv()),
                           free_body("b", Vec3(0.08, 0.02, -0.03), rq(), rv(), 3 * rv())});
  model::ContactPair c;
  c.name = "ab";
  c.segment[0] = 0, c.segment[1] = 1;
  c.ellipsoid[0].semi_axes = Vec3(0.1, 0.07, 0.12);
  c.ellipsoid[0].centre_K = Vec3(0.01, 0, -0.02);
  c.ellipsoid[1].semi_axes = Vec3(0.06, 0.09, 0.05);
  c.law.stiffness = 5e4;
  c.law.damping = 300;
  c.friction.mu = 0.5;
  m.contacts.pairs = {c};
  model::finalize_elements(m);
  return m;
}

TEST(Contact, PairLoadsObeyNewtonsThirdLawAndDissipate) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const model::Model m = random_pair(rng);
    const model::State s = model::initial_state(m);
    model::Data d(m);
    evaluate_elements(m, s, d);
    const int o = m.contacts.pairs[0].channel_offset;
    ASSERT_GT(d.element_out[o], 0.0) << "the pair must overlap";
    const auto& a = d.seg[0];
    const auto& b = d.seg[1];
    const double scale = a.F.norm();
    ASSERT_GT(scale, 1.0);
    EXPECT_LT((a.F + b.F).norm(), 1e-12 * scale);
    // Moments about the inertial origin: M_k (about G_k) + p_IG x F_k sum to zero.
    EXPECT_LT((a.M + a.p_IG.cross(a.F) + b.M + b.p_IG.cross(b.F)).norm(), 1e-12 * scale);
    // Penetration rate by central differences of the depth along the motion (q +- h qdot): it
    // checks the rate formula of contact_pair.cpp (the envelope theorem on G6).
    dynamics::forward_dynamics(m, s, d);  // d.qdot
    const auto depth_at = [&](double h) {
      model::State sh = s;
      sh.q += h * d.qdot;
      model::Data dh(m);
      evaluate_elements(m, sh, dh);
      return dh.element_out[o];
    };
    const double h = 1e-6;
    const double rate = (depth_at(h) - depth_at(-h)) / (2 * h);
    evaluate_elements(m, s, d);
    const double depth = d.element_out[o];
    EXPECT_NEAR(d.element_out[o + 1], std::max(0.0, 5e4 * depth + 300 * rate), 1e-6 * d.element_out[o + 1]);
    // Power of the contact loads = -(k d + c rate) rate + friction power <= -k d rate: damping and
    // friction only take energy out.
    const double power = a.F.dot(a.v_IG) + a.M.dot(a.w_IK) + b.F.dot(b.v_IG) + b.M.dot(b.w_IK);
    const double elastic_power = -5e4 * depth * rate;
    EXPECT_LE(power, elastic_power + 1e-6 * std::abs(elastic_power) + 1e-9) << "trial " << trial;
  }
}

TEST(Contact, ApplyAllocatesNothing) {
  OCCUSIM_REQUIRE_ALLOCATION_COUNTER();
  std::mt19937 rng(5);
  model::Model m = random_pair(rng);
  auto ps = plane_segment(0, Vec3::Constant(0.1), 1e4, 50, 0.3);
  ps.law.permanent_fraction = 0.2;
  ps.law.table.x = {0, 0.01, 0.02};
  ps.law.table.y = {0, 50, 200};
  auto plane = floor_plane(0.05, {ps, plane_segment(1, Vec3::Constant(0.1), 1e4)});
  plane.intrusion.x = {0, 1};
  plane.intrusion.y = {0, 0.01};
  plane.bounded = true;
  plane.axis_u_V = Vec3::UnitX(), plane.axis_v_V = -Vec3::UnitY();
  plane.half_u = plane.half_v = 1.0;
  m.contacts.planes = {plane};
  model::finalize_elements(m);
  const model::State s = model::initial_state(m);
  model::Data d(m);
  evaluate_elements(m, s, d);
  ASSERT_GT(d.element_out[m.contacts.planes[0].segments[0].channel_offset], 0.0);
  ASSERT_GT(d.element_out[m.contacts.pairs[0].channel_offset], 0.0);
  test::AllocationScope scope;
  forces::apply_elements(m, s, d);
  EXPECT_EQ(scope.count(), 0u);
}

TEST(Contact, ChannelsStatesAndBreakpoints) {
  model::Model m = bodies({free_body("a", Vec3::Zero()), free_body("b", Vec3(1, 0, 0))});
  auto plane = floor_plane(0.5, {plane_segment(1, Vec3::Constant(0.1), 1e4), plane_segment(0, Vec3::Constant(0.1), 1e4)});
  plane.segments[1].law.permanent_fraction = 0.3;
  plane.intrusion.x = {0.0, 0.02, 0.05};
  plane.intrusion.y = {0.0, 0.1, 0.1};
  plane.intrusion_dir_V = plane.normal_V;
  model::ContactPair c;
  c.name = "ab";
  c.segment[0] = 0, c.segment[1] = 1;
  c.law.permanent_fraction = 0.1;
  m.contacts.planes = {plane};
  m.contacts.pairs = {c};
  model::finalize_elements(m);
  model::finalize_elements(m);  // idempotent
  std::vector<std::string> names;
  for (const auto& ch : m.element_channels) names.push_back(ch.name + " [" + ch.unit + "]");
  const std::vector<std::string> expected = {
      "plane.floor.force.veh.x [N]", "plane.floor.force.veh.y [N]", "plane.floor.force.veh.z [N]",
      "plane.floor.b.penetration [m]", "plane.floor.b.normal_force [N]", "plane.floor.b.friction_force [N]",
      "plane.floor.a.penetration [m]", "plane.floor.a.normal_force [N]", "plane.floor.a.friction_force [N]",
      "contact.ab.penetration [m]", "contact.ab.normal_force [N]", "contact.ab.friction_force [N]"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(m.nw, 2);
  EXPECT_EQ(m.contacts.planes[0].segments[0].state, -1);
  EXPECT_EQ(m.contacts.planes[0].segments[1].state, 0);
  EXPECT_EQ(m.contacts.pairs[0].state, 1);
  EXPECT_EQ(m.breakpoints, (std::vector<double>{0.0, 0.02, 0.05}));
  m.contacts.planes[0].segments[0].segment = 7;
  EXPECT_THROW(model::finalize_elements(m), std::invalid_argument);
}

// ---- YAML ----------------------------------------------------------------------------------------

const char* kOccupant = R"(
duration: 0.1
occupant: {builtin: ucin-50th-male}
)";

TEST(Contact, YamlPlanesPairsAndEllipsoids) {
  const std::string yaml = std::string(kOccupant) + R"(
planes:
  - name: dash
    point: [0.6, 0, -0.2]
    normal: [-2, 0, 0]
    bounds: {axis: [0, 1, 0], half_widths: [0.7, 0.15], centre: [0.65, 0.1, -0.25]}
    segments: [thigh_left, {segment: leg_left, law: {stiffness: 3e5}, friction: {mu: 0.5, v_slip: 0.02}}]
    law: {stiffness: 2e5, damping: 500, permanent_fraction: 0.3}
    friction: 0.3
    intrusion: {time_unit: ms, unit: mm, table: [[0, 0], [40, 50], [60, 50]]}
  - name: floor
    point: [0, 0, 0.5]
    normal: [0, 0, -1]
    law: {table: [[0, 0], [0.01, 1000], [0.05, 20000]]}
contacts:
  ellipsoids:
    head: [0.1, 0.08, 0.12]
    neck: {semi_axes: [0.05, 0.05, 0.06], centre: [0.01, 0, 0]}
  pairs:
    - {name: chin_chest, segments: [head, upper_torso], law: {stiffness: 1e5}, friction: 0.2}
)";
  const auto sc = scenario::load_string(yaml, "inline.yaml");
  const model::Model& m = sc.model;
  ASSERT_EQ(m.contacts.planes.size(), 2u);
  const auto& dash = m.contacts.planes[0];
  EXPECT_EQ(dash.name, "dash");
  EXPECT_EQ(dash.normal_V, Vec3(-1, 0, 0));
  ASSERT_TRUE(dash.bounded);
  EXPECT_EQ(dash.axis_u_V, Vec3(0, 1, 0));
  EXPECT_TRUE(dash.axis_v_V.isApprox(Vec3(0, 0, -1)));  // n x u = (-x) x y = -z
  EXPECT_EQ(dash.half_u, 0.7);
  EXPECT_EQ(dash.half_v, 0.15);
  EXPECT_TRUE(dash.centre_V.isApprox(Vec3(0.6, 0.1, -0.25)));  // projected onto the plane x = 0.6
  EXPECT_EQ(dash.intrusion_dir_V, Vec3(-1, 0, 0));
  EXPECT_EQ(dash.intrusion.x, (std::vector<double>{0.0, 0.04, 0.06}));
  EXPECT_NEAR(dash.intrusion.y[1], 0.05, 1e-15);
  ASSERT_EQ(dash.segments.size(), 2u);
  EXPECT_EQ(dash.segments[0].segment, m.find_segment("thigh_left"));
  EXPECT_EQ(dash.segments[0].law.stiffness, 2e5);
  EXPECT_EQ(dash.segments[0].law.permanent_fraction, 0.3);
  EXPECT_EQ(dash.segments[0].friction.mu, 0.3);
  EXPECT_EQ(dash.segments[1].law.stiffness, 3e5);
  EXPECT_EQ(dash.segments[1].law.damping, 0.0);
  EXPECT_EQ(dash.segments[1].friction.v_slip, 0.02);
  // Thigh: frustum length 0.432, top (0.085, 0.085), bottom (0.06, 0.06) -> (0.085, 0.085, 0.216).
  EXPECT_TRUE(dash.segments[0].ellipsoid.semi_axes.isApprox(Vec3(0.085, 0.085, 0.216)));
  // Floor: every segment (all twelve have shapes), the head and neck with their overrides.
  const auto& floor = m.contacts.planes[1];
  ASSERT_EQ(floor.segments.size(), m.segments.size());
  const int head = m.find_segment("head"), neck = m.find_segment("neck");
  EXPECT_EQ(floor.segments[head].ellipsoid.semi_axes, Vec3(0.1, 0.08, 0.12));
  EXPECT_EQ(floor.segments[neck].ellipsoid.centre_K, Vec3(0.01, 0, 0));
  EXPECT_EQ(floor.segments[0].ellipsoid.semi_axes, Vec3(0.1199, 0.1763, 0.2195 / 2));  // pelvis
  EXPECT_EQ(floor.segments[3].law.table.y.back(), 20000.0);
  ASSERT_EQ(m.contacts.pairs.size(), 1u);
  const auto& pair = m.contacts.pairs[0];
  EXPECT_EQ(pair.segment[0], head);
  EXPECT_EQ(pair.segment[1], m.find_segment("upper_torso"));
  EXPECT_EQ(pair.ellipsoid[0].semi_axes, Vec3(0.1, 0.08, 0.12));
  EXPECT_EQ(pair.friction.mu, 0.2);
  // Channels: 3 + 3 x 2 (dash) + 3 + 3 x 12 (floor) + 3 (pair); one state (dash thigh_left).
  const auto mine = std::count_if(m.element_channels.begin(), m.element_channels.end(), [](const auto& ch) {
    return ch.name.starts_with("plane.") || ch.name.starts_with("contact.");
  });
  EXPECT_EQ(mine, 9 + 39 + 3);
  EXPECT_GE(dash.segments[0].state, 0);
  EXPECT_EQ(dash.segments[1].state, -1);
  EXPECT_EQ(pair.state, -1);
  EXPECT_TRUE(std::find(m.breakpoints.begin(), m.breakpoints.end(), 0.04) != m.breakpoints.end());
}

TEST(Contact, YamlContactsAsPlainListOfPairs) {
  const std::string yaml = std::string(kOccupant) + R"(
contacts:
  - {name: knees, segments: [thigh_left, thigh_right], law: {stiffness: 1e5, damping: 100}}
  - {name: arm_torso, segments: [upper_arm_left, upper_torso], law: {stiffness: 1e5}}
)";
  const auto sc = scenario::load_string(yaml, "inline.yaml");
  ASSERT_EQ(sc.model.contacts.pairs.size(), 2u);
  EXPECT_EQ(sc.model.contacts.pairs[1].name, "arm_torso");
  EXPECT_EQ(sc.model.contacts.pairs[0].law.damping, 100.0);
}

// "path: message" of every diagnostic of the built-in occupant with `yaml` appended.
std::vector<std::string> error_lines(const std::string& yaml) {
  std::vector<std::string> out;
  for (const auto& d : test::errors_of(std::string(kOccupant) + yaml)) out.push_back(d.path + ": " + d.message);
  return out;
}

bool has(const std::vector<std::string>& errors, const std::string& what) {
  for (const auto& e : errors)
    if (e.find(what) != std::string::npos) return true;
  return false;
}

TEST(Contact, YamlMistakes) {
  // Each mistake with its key path (the bad files in tests/data/bad/contact_*.yaml check lines).
  auto e = error_lines(R"(
planes:
  - {name: a, point: [0, 0, 0], normal: [0, 0, -1], law: {stiffness: 1}, segments: [head, head]}
  - {name: a, point: [0, 0, 0], normal: [0, 0, -1], law: {stiffness: 1}}
  - {name: "b c", point: [0, 0], normal: [0, 0, -1]}
  - {name: d, point: [0, 0, 0], normal: [0, 0, 1], law: {stiffness: 1},
     bounds: {axis: [0, 1, 1], half_widths: [1, 0]}}
  - {name: e, point: [0, 0, 0], normal: [0, 0, 1], segments: [head],
     intrusion: {table: [[0, 0]], direction: [0, 0, 0], unit: inch}}
contacts:
  ellipsoids: {haed: [1, 1, 1], neck: [0.1, -0.1, 0.1]}
  pairs:
    - {name: p, segments: [head, upper_torso, neck], law: {stiffness: 1}}
    - {name: q, segments: [head], law: {stiffness: 1}}
)");
  EXPECT_TRUE(has(e, "planes[0].segments[1]: segment \"head\" is listed twice")) << e.size();
  EXPECT_TRUE(has(e, "planes[1].name: duplicate plane name \"a\""));
  EXPECT_TRUE(has(e, "planes[2].name: expected a plane name of letters"));
  EXPECT_TRUE(has(e, "planes[2].point: expected a list of 3 numbers"));
  EXPECT_TRUE(has(e, "planes[2]: missing `law`"));
  EXPECT_TRUE(has(e, "planes[3].bounds.axis: the rectangle axis must lie in the plane"));
  EXPECT_TRUE(has(e, "planes[3].bounds.half_widths[1]: expected a positive number"));
  EXPECT_TRUE(has(e, "planes[4]: missing `law`"));
  EXPECT_TRUE(has(e, "planes[4].intrusion.direction: expected a non-zero direction"));
  EXPECT_TRUE(has(e, "planes[4].intrusion.unit: unknown length unit \"inch\""));
  EXPECT_TRUE(has(e, "contacts.ellipsoids.haed: unknown segment \"haed\"; did you mean `head`?"));
  EXPECT_TRUE(has(e, "contacts.ellipsoids.neck[1]: expected a positive number"));
  EXPECT_TRUE(has(e, "contacts.pairs[0].segments: expected a list of 2 segment names"));
  EXPECT_TRUE(has(e, "contacts.pairs[1].segments: expected at least 2"));
}

}  // namespace
}  // namespace occusim
