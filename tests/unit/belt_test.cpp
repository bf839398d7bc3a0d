// Belts (issue 3.2): the tension law, the loads against a brute-force gradient of the elastic
// energy, equal tension through frictionless points (a bead's static equilibrium), the load
// limiter's implicit rate law, the pretensioner profile, YAML parsing, no allocation in apply.
// Physics runs are in tests/validation/belt_validation_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../support/alloc_counter.hpp"
#include "../support/small_models.hpp"
#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/dynamics/kinematics.hpp"
#include "occusim/forces/belt.hpp"
#include "occusim/setup/fit_elements.hpp"
#include "occusim/scenario/scenario.hpp"

namespace occusim {
namespace {

using model::Belt;
using model::BeltPoint;

using test::free_body;

BeltPoint vehicle_point(const Vec3& p) { return {-1, p, ""}; }
BeltPoint body_point(int k, const Vec3& p, const std::string& name = "") { return {k, p, name}; }

void finish(model::Model& m) {
  EXPECT_TRUE(setup::fit_elements(m).empty());
  model::finalize_elements(m);
}

// Kinematics at s, loads cleared, belts applied.
void evaluate_belts(const model::Model& m, const model::State& s, model::Data& d) {
  test::kinematics_at(m, s, d);
  dynamics::clear_loads(d);
  d.wdot.setZero();
  forces::apply_belts(m, s, d);
}

TEST(Belt, ElasticLawLinearAndTable) {
  Belt b;
  b.stiffness = 2.0e4;
  EXPECT_EQ(forces::belt_elastic_tension(b, -0.1), 0.0);
  EXPECT_EQ(forces::belt_elastic_tension(b, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(forces::belt_elastic_tension(b, 0.05), 1000.0);
  EXPECT_DOUBLE_EQ(forces::belt_strain_at(b, 1000.0), 0.05);
  b.table.x = {0.0, 0.1, 0.2};
  b.table.y = {0.0, 1000.0, 3000.0};
  EXPECT_EQ(forces::belt_elastic_tension(b, -0.01), 0.0);
  EXPECT_DOUBLE_EQ(forces::belt_elastic_tension(b, 0.05), 500.0);
  EXPECT_DOUBLE_EQ(forces::belt_elastic_tension(b, 0.15), 2000.0);
  EXPECT_DOUBLE_EQ(forces::belt_elastic_tension(b, 0.3), 5000.0);  // last slope 20 kN per strain
  EXPECT_DOUBLE_EQ(forces::belt_strain_at(b, 2000.0), 0.15);
  EXPECT_DOUBLE_EQ(forces::belt_strain_at(b, 5000.0), 0.3);
  b.table.x = {0.0, 0.02, 0.1};  // toe region: slack until 2 % strain
  b.table.y = {0.0, 0.0, 800.0};
  EXPECT_EQ(forces::belt_elastic_tension(b, 0.01), 0.0);
  EXPECT_DOUBLE_EQ(forces::belt_strain_at(b, 400.0), 0.06);
}

// Anchor at the origin, one body 0.8 m ahead: L(0) = 0.8 m.
model::Model straight_belt(double slack, double pretension, bool table) {
  model::Model m;
  m.segments.push_back(free_body("bob", 10.0, Vec3(0.8, 0, 0)));
  m.gravity_I.setZero();
  m = model::build(m);
  Belt b;
  b.name = "b";
  b.points = {vehicle_point(Vec3::Zero()), body_point(0, Vec3::Zero())};
  b.stiffness = 5.0e4;
  if (table) {
    b.table.x = {0.0, 0.01, 0.05};
    b.table.y = {0.0, 100.0, 2100.0};
  }
  b.slack = slack;
  b.pretension = pretension;
  m.belts.push_back(b);
  finish(m);
  return m;
}

TEST(Belt, SlackAndPretensionSetTheReferenceLength) {
  for (bool table : {false, true}) {
    SCOPED_TRACE(table ? "table" : "linear");
    const model::Model slack = straight_belt(0.05, 0.0, table);
    EXPECT_DOUBLE_EQ(slack.belts[0].initial_length, 0.8);
    EXPECT_DOUBLE_EQ(slack.belts[0].reference_length, 0.85);
    for (double P : {60.0, 1500.0}) {  // on the table: in its first and second stretch
      const model::Model m = straight_belt(0.0, P, table);
      model::Data d(m);
      evaluate_belts(m, model::initial_state(m), d);
      EXPECT_NEAR(d.element_out[m.belts[0].channels.tension], P, 1e-9 * P);  // the initial tension is P
      EXPECT_DOUBLE_EQ(d.element_out[m.belts[0].channels.length], 0.8);   // length channel
    }
  }
}

// Independent elastic energy of a linear belt: U = k (L - L0)^2 / (2 L0) when taut.
double belt_energy(const Belt& b, const std::vector<Vec3>& p) {
  double L = 0.0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) L += (p[i + 1] - p[i]).norm();
  const double stretch = L - b.reference_length;
  return stretch > 0.0 ? b.stiffness * stretch * stretch / (2.0 * b.reference_length) : 0.0;
}

// Every point's position, computed here from the segment poses (p = p_IG + R_IK p_K).
std::vector<Vec3> point_positions(const Belt& b, const model::Data& d) {
  std::vector<Vec3> p;
  for (const BeltPoint& pt : b.points)
    p.push_back(pt.on_body() ? Vec3(d.seg[pt.segment].p_IG + d.seg[pt.segment].R_IK * pt.p)
                             : Vec3(d.vehicle.p_IV + d.vehicle.R_IV * pt.p));
  return p;
}

// Two free bodies; the webbing: anchor -> body 0 -> body 1 -> body 0 (second point) -> anchor.
model::Model two_body_belt() {
  model::Model m;
  m.segments.push_back(free_body("a", 8.0, Vec3(0.3, -0.1, 0.2)));
  m.segments.push_back(free_body("c", 5.0, Vec3(0.2, 0.3, -0.1)));
  m.gravity_I.setZero();
  m = model::build(m);
  Belt b;
  b.name = "web";
  b.points = {vehicle_point(Vec3(-0.4, -0.5, 0.1)), body_point(0, Vec3(0.05, 0.1, -0.02)),
              body_point(1, Vec3(-0.04, 0.02, 0.08)), body_point(0, Vec3(0.1, -0.06, 0.03)),
              vehicle_point(Vec3(-0.3, 0.6, -0.2))};
  b.parts = {{"first", 0, 2}, {"second", 2, 4}};
  b.stiffness = 3.0e4;
  m.belts.push_back(b);
  finish(m);
  return m;
}

TEST(Belt, ForceIsMinusGradientOfElasticEnergy) {
  model::Model m = two_body_belt();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int trial = 0; trial < 5; ++trial) {
    model::State s = model::initial_state(m);
    for (const auto& seg : m.segments) {
      for (int i = 0; i < 3; ++i) s.q[seg.q_index + i] += u(rng);
      const Quat r = Quat::UnitRandom();
      s.q.segment<4>(seg.q_index + 3) << r.w(), r.x(), r.y(), r.z();
    }
    s.vehicle.q_IV = Quat::UnitRandom();  // vehicle axes differ from inertial ones
    model::Data d(m);
    test::kinematics_at(m, s, d);
    Belt& b = m.belts[0];
    const std::vector<Vec3> p = point_positions(b, d);
    b.reference_length = 0.0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) b.reference_length += (p[i + 1] - p[i]).norm();
    b.reference_length *= 0.9;  // 10 % stretch
    evaluate_belts(m, s, d);
    const double h = 1e-6;
    const Mat3 R_VI = d.vehicle.R_IV.transpose();
    // Point by point: the channel force (vehicle axes) against -dU/dp_i.
    int channel = b.channels.points;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!b.points[i].on_body()) continue;
      Vec3 grad;
      for (int j = 0; j < 3; ++j) {
        std::vector<Vec3> plus = p, minus = p;
        plus[i][j] += h;
        minus[i][j] -= h;
        grad[j] = (belt_energy(b, plus) - belt_energy(b, minus)) / (2.0 * h);
      }
      const Vec3 f_V = d.element_out.segment<3>(channel);
      channel += 3;
      EXPECT_LT((f_V - R_VI * -grad).norm(), 1e-6 * grad.norm()) << "point " << i;
    }
    // Segment resultants: translate the segment (force through G), rotate it about G (couple).
    for (int k = 0; k < 2; ++k) {
      Vec3 dU_dx = Vec3::Zero(), dU_dtheta = Vec3::Zero();
      for (int j = 0; j < 3; ++j) {
        for (double sign : {1.0, -1.0}) {
          std::vector<Vec3> moved = p, turned = p;
          const Mat3 R = Eigen::AngleAxisd(sign * h, Vec3::Unit(j)).toRotationMatrix();
          for (std::size_t i = 0; i < p.size(); ++i) {
            if (b.points[i].segment != k) continue;
            moved[i][j] += sign * h;
            turned[i] = d.seg[k].p_IG + R * (p[i] - d.seg[k].p_IG);
          }
          dU_dx[j] += sign * belt_energy(b, moved) / (2.0 * h);
          dU_dtheta[j] += sign * belt_energy(b, turned) / (2.0 * h);
        }
      }
      EXPECT_LT((d.seg[k].F + dU_dx).norm(), 1e-6 * dU_dx.norm()) << "segment " << k;
      EXPECT_LT((d.seg[k].M + dU_dtheta).norm(), 1e-6 * dU_dtheta.norm()) << "segment " << k;
    }
    // One tension in every part (frictionless slip), equal to the belt's.
    const double T = d.element_out[b.channels.tension];
    EXPECT_GT(T, 0.0);
    EXPECT_EQ(d.element_out[b.channels.parts], T);
    EXPECT_EQ(d.element_out[b.channels.parts + 2], T);
  }
}

TEST(Belt, CollinearIntermediatePointFeelsNoForce) {
  model::Model m;
  m.segments.push_back(free_body("ring", 1.0, Vec3(0.3, 0, 0)));
  m = model::build(m);
  Belt b;
  b.name = "line";
  b.points = {vehicle_point(Vec3::Zero()), body_point(0, Vec3::Zero()), vehicle_point(Vec3(1, 0, 0))};
  b.stiffness = 1e4;
  b.pretension = 300.0;
  m.belts.push_back(b);
  finish(m);
  model::Data d(m);
  evaluate_belts(m, model::initial_state(m), d);
  EXPECT_NEAR(d.element_out[m.belts[0].channels.tension], 300.0, 1e-9);
  EXPECT_LT(d.seg[0].F.norm(), 1e-9);  // T (u_prev + u_next) = T (-x + x) = 0
}

// Damping acts on the strain rate de/dt = (dL/dt) / L0, with dL/dt here a central difference of the
// length along the motion: q(t +- h) = q +- h qdot (qdot from the engine's coordinate rates).
TEST(Belt, DampingActsOnTheStrainRate) {
  model::Model m = two_body_belt();
  m.belts[0].damping = 800.0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  model::State s = model::initial_state(m);
  s.vehicle.q_IV = Quat::UnitRandom();
  for (int i = 0; i < m.nv; ++i) s.u[i] = u(rng);
  model::Data d(m);
  test::kinematics_at(m, s, d);
  dynamics::calc_qdot(m, s, d);
  const VecX qdot = d.qdot;
  const auto length_at = [&](double dt) {
    model::State moved = s;
    moved.q += dt * qdot;
    model::Data dm(m);
    test::kinematics_at(m, moved, dm);
    const std::vector<Vec3> p = point_positions(m.belts[0], dm);
    double L = 0.0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) L += (p[i + 1] - p[i]).norm();
    return L;
  };
  const Belt& b = m.belts[0];
  const double h = 1e-6, L = length_at(0.0);
  double L_dot = (length_at(h) - length_at(-h)) / (2.0 * h);
  if (L_dot < 0.0) {  // make the webbing lengthen, so the damper adds to the tension
    s.u = -s.u;
    L_dot = -L_dot;
  }
  m.belts[0].reference_length = 0.95 * L;
  evaluate_belts(m, s, d);
  const double e = (L - b.reference_length) / b.reference_length;
  ASSERT_GT(std::abs(L_dot), 0.1);
  EXPECT_NEAR(d.element_out[b.channels.tension], b.stiffness * e + b.damping * L_dot / b.reference_length, 1e-6);
}

// A bead (free body) hanging under gravity on a belt between anchors A and B at different heights.
// With one tension on both sides the bead rests where both stretches make the same angle theta with
// the vertical: sin(theta) = d / L, 2 T cos(theta) = m g, T = k (L - L0) / L0; solved here for L.
TEST(Belt, BeadOnFrictionlessBeltRestsAtEqualAngles) {
  const double k = 2.0e3, L0 = 1.0, mass = 5.0, g = 9.80665, span = 0.8, rise = -0.3;  // B 0.3 m above A
  const auto residual = [&](double L) {
    return 2.0 * k * (L - L0) / L0 * std::sqrt(1.0 - span * span / (L * L)) - mass * g;
  };
  double lo = L0, hi = 2.0 * L0;
  for (int i = 0; i < 200; ++i) (residual(0.5 * (lo + hi)) > 0.0 ? hi : lo) = 0.5 * (lo + hi);
  const double L = 0.5 * (lo + hi), sin_t = span / L, cos_t = std::sqrt(1.0 - sin_t * sin_t);
  const double l1 = 0.5 * (L + rise / cos_t);  // from A: l1 cos = z_P, and l1 - l2 = rise / cos
  const Vec3 P(l1 * sin_t, 0.0, l1 * cos_t);
  model::Model m;
  m.segments.push_back(free_body("bead", mass, P));
  m = model::build(m);
  Belt b;
  b.name = "rope";
  b.points = {vehicle_point(Vec3::Zero()), body_point(0, Vec3::Zero()), vehicle_point(Vec3(span, 0, rise))};
  b.parts = {{"left", 0, 1}, {"right", 1, 2}};
  b.stiffness = k;
  m.belts.push_back(b);
  model::finalize_elements(m);
  m.belts[0].reference_length = L0;
  model::Data d(m);
  const model::State s = model::initial_state(m);
  ASSERT_TRUE(dynamics::forward_dynamics(m, s, d));
  EXPECT_LT(d.udot.head<3>().norm(), 1e-9 * g);  // at rest: no acceleration
  const double* out = d.element_out.data() + m.belts[0].channels.parts;
  EXPECT_NEAR(out[0], k * (L - L0) / L0, 1e-9 * k);
  EXPECT_NEAR(out[1], l1, 1e-12);
  EXPECT_NEAR(out[3], L - l1, 1e-12);
  // The same bead 1 cm to the side is pushed back towards the equal-angle point.
  model::Model moved = m;
  moved.segments[0].q0[0] += 0.01;
  model::Data d2(moved);
  ASSERT_TRUE(dynamics::forward_dynamics(moved, model::initial_state(moved), d2));
  EXPECT_LT(d2.udot[0], -0.01);
}

// The load limiter's rate law solves T = cap + c_payout w' together with T = T_el(e) + c de/dt,
// where de/dt includes the payout and the pretensioner: checked against a finite difference of e.
TEST(Belt, LimiterTensionSatisfiesBothLaws) {
  Belt b;
  b.stiffness = 1.0e5;
  b.damping = 500.0;
  b.reference_length = 1.0;
  b.limiter = {3000.0, 10.0};
  b.pretensioner = {0.01, 0.02, 0.04};
  const double L = 1.02, L_dot = 2.0, t = 0.017, w = 0.003;
  const forces::BeltTension bt = forces::belt_tension(b, L, L_dot, t, w);
  ASSERT_GT(bt.payout_rate, 0.0);
  const auto strain = [&](double dt) {
    const double L_r = b.reference_length - b.pretensioner.retraction(t + dt) + w + bt.payout_rate * dt;
    return (L + L_dot * dt - L_r) / L_r;
  };
  const double h = 1e-7, e = strain(0.0), e_dot = (strain(h) - strain(-h)) / (2.0 * h);
  EXPECT_NEAR(bt.strain, e, 1e-15);
  EXPECT_NEAR(bt.tension, b.limiter.force + b.limiter.payout_damping * bt.payout_rate, 1e-9);
  EXPECT_NEAR(bt.tension, b.stiffness * e + b.damping * e_dot, 1e-5);
  // Below the cap: no payout, the same tension law.
  b.limiter.force = 1e5;
  const forces::BeltTension below = forces::belt_tension(b, L, L_dot, t, w);
  EXPECT_EQ(below.payout_rate, 0.0);
  EXPECT_GT(below.tension, bt.tension);
  // Slack: nothing at all.
  EXPECT_EQ(forces::belt_tension(b, 0.9, 5.0, t, w).tension, 0.0);
}

TEST(Belt, PretensionerProfile) {
  const model::Pretensioner p{0.005, 0.01, 0.08};
  EXPECT_EQ(p.retraction(0.0), 0.0);
  EXPECT_EQ(p.retraction(0.005), 0.0);
  EXPECT_DOUBLE_EQ(p.retraction(0.01), 0.04);  // half of it at half the time
  EXPECT_DOUBLE_EQ(p.retraction(0.015), 0.08);
  EXPECT_DOUBLE_EQ(p.retraction(1.0), 0.08);
  EXPECT_EQ(p.retraction_rate(0.004), 0.0);
  EXPECT_EQ(p.retraction_rate(0.016), 0.0);
  for (double t : {0.006, 0.008, 0.0123, 0.0149}) {
    const double h = 1e-8;
    EXPECT_NEAR(p.retraction_rate(t), (p.retraction(t + h) - p.retraction(t - h)) / (2 * h), 1e-6);
  }
  EXPECT_DOUBLE_EQ(p.retraction_rate(0.01), 1.5 * 0.08 / 0.01);  // peak rate 3/2 length/duration
}

TEST(Belt, ApplyAllocatesNothing) {
  OCCUSIM_REQUIRE_ALLOCATION_COUNTER();
  model::Model m = two_body_belt();
  m.belts[0].damping = 100.0;
  m.belts[0].limiter = {50.0, 10.0};
  m.belts[0].pretensioner = {0.0, 0.01, 0.02};
  m.belts[0].reference_length *= 0.95;
  model::finalize_elements(m);
  model::Data d(m);
  model::State s = model::initial_state(m);
  s.t = 0.004;
  s.u.setConstant(0.3);
  test::kinematics_at(m, s, d);
  dynamics::clear_loads(d);
  test::AllocationScope scope;
  forces::apply_belts(m, s, d);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_GT(d.wdot[m.belts[0].state_offset], 0.0);  // the limiter is paying out
}

// ---- YAML ----------------------------------------------------------------------------------------

const char* kBeltYaml = R"(
duration: 0.1
gravity: off
occupant: {builtin: ucin-50th-male}
belts:
  - name: lap
    points:
      - {vehicle: [-0.15, -0.25, 0.2]}
      - {segment: pelvis, point: [0.0878, -0.12, -0.03]}
      - {segment: pelvis, point: [0.0878, 0.12, -0.03]}
      - {vehicle: [-0.12, 0.22, 0.17], name: buckle}
    stiffness: [[0, 0], [0.02, 1000], [0.07, 10000]]
    damping: 150
    pretension: 40
    parts: [{name: across, from: 1, to: 2}, {name: rest, from: 2, to: buckle}]
    load_limiter: {force: 6000, payout_damping: 5}
    pretensioner: {start: 0.005, duration: 0.01, length: 0.03}
  - name: sash
    points:
      - {vehicle: [-0.30, -0.30, -0.55]}
      - {segment: upper_torso, point: [0.0874, -0.115, -0.165], name: shoulder}
      - {segment: upper_torso, point: [0.1025, 0.09, 0.15]}
      - {vehicle: [-0.12, 0.22, 0.17]}
    stiffness: 1.43e5
    slack: 0.01
)";

TEST(Belt, YamlSectionIsRead) {
  const auto sc = scenario::load_string(kBeltYaml, "belts.yaml");
  const model::Model& m = sc.model;
  ASSERT_EQ(m.belts.size(), 2u);
  const Belt& lap = m.belts[0];
  EXPECT_EQ(lap.name, "lap");
  ASSERT_EQ(lap.points.size(), 4u);
  EXPECT_EQ(lap.points[0].segment, -1);
  EXPECT_EQ(lap.points[1].segment, m.find_segment("pelvis"));
  EXPECT_EQ(lap.points[2].p, Vec3(0.0878, 0.12, -0.03));
  EXPECT_EQ(lap.table.x.size(), 3u);
  EXPECT_EQ(lap.damping, 150.0);
  EXPECT_EQ(lap.pretension, 40.0);
  EXPECT_EQ(lap.limiter.force, 6000.0);
  EXPECT_EQ(lap.limiter.payout_damping, 5.0);
  EXPECT_EQ(lap.pretensioner.length, 0.03);
  ASSERT_EQ(lap.parts.size(), 2u);
  EXPECT_EQ(lap.parts[1].to, 3);  // by point name
  EXPECT_LT(lap.reference_length, lap.initial_length);  // pretensioned
  const Belt& sash = m.belts[1];
  EXPECT_EQ(sash.stiffness, 1.43e5);
  EXPECT_NEAR(sash.reference_length, sash.initial_length + 0.01, 1e-15);
  EXPECT_LT(lap.state_offset, m.nw);  // its payout state
  std::vector<std::string> names;  // the belt channels (other elements may add theirs)
  for (const auto& c : m.element_channels)
    if (c.name.starts_with("belt.")) names.push_back(c.name);
  const std::vector<std::string> expected = {
      "belt.lap.tension", "belt.lap.length", "belt.lap.strain", "belt.lap.payout", "belt.lap.retraction",
      "belt.lap.across.tension", "belt.lap.across.length", "belt.lap.rest.tension", "belt.lap.rest.length",
      "belt.lap.pelvis_1.force.veh.x", "belt.lap.pelvis_1.force.veh.y", "belt.lap.pelvis_1.force.veh.z",
      "belt.lap.pelvis_2.force.veh.x", "belt.lap.pelvis_2.force.veh.y", "belt.lap.pelvis_2.force.veh.z",
      "belt.sash.tension", "belt.sash.length", "belt.sash.strain",
      "belt.sash.shoulder.force.veh.x", "belt.sash.shoulder.force.veh.y", "belt.sash.shoulder.force.veh.z",
      "belt.sash.upper_torso.force.veh.x", "belt.sash.upper_torso.force.veh.y", "belt.sash.upper_torso.force.veh.z"};
  EXPECT_EQ(names, expected);
}

// The 3-point belt of tests/data/scenarios/belted_50th.yaml (docs/belts.md): body points on the
// contact surfaces of their segments, lap anchors at 30-75 deg from the horizontal seen from the
// H-point (FMVSS 210 S4.3.1.1), the D-ring above and behind the shoulder, just taut at t = 0.
// FMVSS 209 S4.4: the length of a Type 1 (lap) assembly between its anchorages may grow by at most
// 14 in (356 mm) when its loop is loaded with 5,000 lbf, i.e. 2,500 lbf = 11,120 N in each strand;
// a Type 2's pelvic restraint by at most 20 in (508 mm) at 2,500 lbf (as quoted in NHTSA's
// interpretation letter to D. Kubehl, 1992, nhtsa.gov/node/127546). The shipped webbing (every
// belt of the example scenarios) stretches far less, as webbing alone must.
TEST(Belt, ShippedWebbingMeetsTheFmvss209ExtensionLimits) {
  for (const char* file : {"sled-test", "frontal-lap", "frontal-lap-shoulder", "guardrail-lap-shoulder", "default"}) {
    const scenario::Scenario sc =
        scenario::load_file(std::string(OCCUSIM_SOURCE_DIR) + "/scenarios/" + file + ".yaml");
    for (const model::Belt& b : sc.model.belts) {
      const double extension = b.reference_length * forces::belt_strain_at(b, 11120.0);  // [m]
      EXPECT_LT(extension, 0.356) << file << ": belt " << b.name;
      EXPECT_GT(extension, 0.0);
    }
  }
}

TEST(Belt, Belted50thScenarioGeometry) {
  const auto sc = scenario::load_file(std::string(OCCUSIM_SOURCE_DIR) + "/tests/data/scenarios/belted_50th.yaml");
  const model::Model& m = sc.model;
  ASSERT_EQ(m.belts.size(), 1u);
  const Belt& b = m.belts[0];
  int body_points = 0;
  for (const BeltPoint& pt : b.points) {
    if (!pt.on_body()) continue;
    ++body_points;
    const model::Shape& shape = m.segments[pt.segment].shape;
    ASSERT_EQ(shape.kind, model::Shape::Kind::EllipticCylinder);
    const double ex = pt.p.x() / shape.ax_top, ey = pt.p.y() / shape.ay_top;
    EXPECT_NEAR(ex * ex + ey * ey, 1.0, 2e-3) << pt.name << " is not on the surface";
    EXPECT_LE(std::abs(pt.p.z()), shape.length / 2) << pt.name;
    EXPECT_GT(pt.p.x(), 0.0) << pt.name << " is not in front";
  }
  EXPECT_EQ(body_points, 6);
  model::Data d(m);
  const model::State s = model::initial_state(m);
  evaluate_belts(m, s, d);
  EXPECT_EQ(d.element_out[b.channels.tension], 0.0);                 // tension
  EXPECT_NEAR(d.element_out[b.channels.strain], 0.0, 1e-15);   // strain: just taut
  const Vec3 H = 0.5 * (d.seg[m.find_segment("thigh_left")].p_IO + d.seg[m.find_segment("thigh_right")].p_IO);
  const auto point = [&](const std::string& name) {
    for (const BeltPoint& pt : b.points)
      if (pt.name == name) return forces::belt_point_motion(pt, d).p;
    ADD_FAILURE() << "no point " << name;
    return Vec3(Vec3::Zero());
  };
  for (const char* anchor : {"buckle", "lap_anchor"}) {
    const Vec3 r = point(anchor) - H;  // vehicle = inertial axes at t = 0
    EXPECT_LT(r.x(), 0.0) << anchor << " behind the H-point";
    const double angle = std::atan2(r.z(), -r.x()) * 180.0 / 3.141592653589793;  // below the horizontal
    EXPECT_GE(angle, 30.0) << anchor;
    EXPECT_LE(angle, 75.0) << anchor;
  }
  const Vec3 shoulder = point("shoulder"), d_ring = point("d_ring");
  EXPECT_LT(d_ring.x(), shoulder.x());  // behind
  EXPECT_LT(d_ring.z(), shoulder.z());  // above (z down)
  EXPECT_LT(d_ring.y(), shoulder.y());  // outboard (left)
}

}  // namespace
}  // namespace occusim
