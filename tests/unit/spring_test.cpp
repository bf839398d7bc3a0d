// Springs (issue 19: the element type added through the one list, model/element_types.hpp): the
// loads against a central-difference gradient of the elastic energy, Newton's third law with
// collinear forces, the analytic undamped and damped oscillator, a strap that never pushes, energy
// conservation in a tumbling two-body run, the YAML and its channels.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../support/small_models.hpp"
#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/dynamics/kinematics.hpp"
#include "occusim/forces/spring.hpp"
#include "occusim/output/model_json.hpp"
#include "occusim/scenario/scenario.hpp"

namespace occusim {
namespace {

using test::free_body;

model::SpringEnd on_body(int k, const Vec3& p) { return {k, p}; }
model::SpringEnd on_vehicle(const Vec3& p) { return {-1, p}; }

// Two free bodies joined by a spring between points off their mass centres; no gravity.
model::Model two_bodies(double k, double c, double length, bool tension_only = false) {
  model::Model m;
  m.gravity_I = Vec3::Zero();
  m.segments = {free_body("a", 2.0, Vec3(0.0, 0.0, 0.0), Vec3(0.3, -0.2, 0.1)),
                free_body("b", 3.0, Vec3(0.5, 0.1, -0.2), Vec3(-0.1, 0.4, 0.2))};
  m.segments[0].u0.tail<3>() = Vec3(2.0, -1.0, 3.0);
  m.segments[1].u0.tail<3>() = Vec3(-1.5, 2.5, 0.5);
  m = model::build(m);
  model::Spring s;
  s.name = "tether";
  s.end[0] = on_body(0, Vec3(0.05, -0.03, 0.08));
  s.end[1] = on_body(1, Vec3(-0.04, 0.06, -0.02));
  s.stiffness = k;
  s.damping = c;
  s.length = length;
  s.tension_only = tension_only;
  m.springs.push_back(s);
  model::finalize_elements(m);
  return m;
}

struct Loads {
  Vec3 F[2], M[2];
  double V = 0.0;
};

Loads loads_at(const model::Model& m, const model::State& s) {
  model::Data d(m);
  test::kinematics_at(m, s, d);
  dynamics::clear_loads(d);
  forces::apply_springs(m, s, d);
  Loads l;
  for (int k = 0; k < 2; ++k) l.F[k] = d.seg[k].F, l.M[k] = d.seg[k].M;
  l.V = forces::spring_energy(m, d);
  return l;
}

// Body k translated by h along axis i (its free joint's position, vehicle = inertial axes here).
model::State translated(const model::Model& m, model::State s, int k, int i, double h) {
  s.q[m.segments[k].q_index + i] += h;
  return s;
}

// Body k rotated by angle h about the inertial axis i: R_IK -> Rot(h e_i) R_IK (quaternion w,x,y,z).
model::State rotated(const model::Model& m, model::State s, int k, int i, double h) {
  const int q = m.segments[k].q_index + 3;
  const Eigen::Quaterniond r(Eigen::AngleAxisd(h, Vec3::Unit(i)));
  const Eigen::Quaterniond q0(s.q[q], s.q[q + 1], s.q[q + 2], s.q[q + 3]);
  const Eigen::Quaterniond q1 = r * q0;
  s.q[q] = q1.w(), s.q[q + 1] = q1.x(), s.q[q + 2] = q1.y(), s.q[q + 3] = q1.z();
  return s;
}

// The undamped loads are the negative gradient of V: F_k = -dV/dx_k, M_k = -dV/dtheta_k (about G_k,
// inertial axes), by central differences. Independent of (S1): only V is used on the right.
TEST(Spring, LoadsAreTheNegativeGradientOfItsEnergy) {
  for (const bool tension_only : {false, true}) {
    const model::Model m = two_bodies(3000.0, 0.0, 0.2, tension_only);
    model::State s = model::initial_state(m);
    s.u.setZero();  // no damping term either way
    const Loads l = loads_at(m, s);
    ASSERT_GT(l.V, 1.0);  // stretched: 0.2 m free, about 0.55 m apart
    const double h = 1e-6;
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 3; ++i) {
        const double dV_dx = (loads_at(m, translated(m, s, k, i, h)).V - loads_at(m, translated(m, s, k, i, -h)).V) / (2 * h);
        const double dV_dt = (loads_at(m, rotated(m, s, k, i, h)).V - loads_at(m, rotated(m, s, k, i, -h)).V) / (2 * h);
        EXPECT_NEAR(l.F[k][i], -dV_dx, 1e-5 * l.F[k].norm()) << "body " << k << " axis " << i;
        EXPECT_NEAR(l.M[k][i], -dV_dt, 1e-5 * (1.0 + l.M[k].norm())) << "body " << k << " axis " << i;
      }
  }
}

// Equal, opposite and collinear: no net force, no net moment about the origin (with damping too).
TEST(Spring, KeepsMomentumAndAngularMomentum) {
  const model::Model m = two_bodies(3000.0, 40.0, 0.2);
  const model::State s = model::initial_state(m);
  model::Data d(m);
  test::kinematics_at(m, s, d);
  const Loads l = loads_at(m, s);
  EXPECT_LT((l.F[0] + l.F[1]).norm(), 1e-12 * l.F[0].norm());
  const Vec3 H = l.M[0] + d.seg[0].p_IG.cross(l.F[0]) + l.M[1] + d.seg[1].p_IG.cross(l.F[1]);
  EXPECT_LT(H.norm(), 1e-12 * l.F[0].norm());
}

// A mass on a spring to a vehicle point, along x, at its mass centre (no moment): x(t) of the
// damped linear oscillator, m x'' + c x' + k (x - L0) = 0 from x(0) = L0 + A, x'(0) = 0:
//   x = L0 + A e^{-zeta w t} (cos(w_d t) + zeta / sqrt(1 - zeta^2) sin(w_d t)),
//   w = sqrt(k / m), zeta = c / (2 sqrt(k m)), w_d = w sqrt(1 - zeta^2).
void expect_oscillator(double c) {
  const double mass = 1.5, k = 600.0, L0 = 0.3, A = 0.05;
  model::Model m;
  m.gravity_I = Vec3::Zero();
  m.segments = {free_body("mass", mass, Vec3(L0 + A, 0.0, 0.0))};
  m = model::build(m);
  model::Spring s;
  s.name = "coil";
  s.end[0] = on_body(0, Vec3::Zero());
  s.end[1] = on_vehicle(Vec3::Zero());
  s.stiffness = k;
  s.damping = c;
  s.length = L0;
  m.springs.push_back(s);
  model::finalize_elements(m);
  const double w = std::sqrt(k / mass), zeta = c / (2.0 * std::sqrt(k * mass)), wd = w * std::sqrt(1 - zeta * zeta);
  double worst = 0.0;
  const sim::Result r = sim::run(m, test::tight_options(0.5, 1000.0), [&](const model::State& st, const model::Data& d) {
    const double t = st.t;
    const double x = L0 + A * std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
    worst = std::max(worst, std::abs(d.seg[0].p_IG.x() - x));
    EXPECT_NEAR(d.element_out[m.springs[0].channels.length], d.seg[0].p_IG.x(), 1e-12);  // length channel
  });
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_LT(worst, 1e-7 * A) << "damping " << c;
}

TEST(Spring, UndampedOscillatorMatchesTheAnalyticSolution) { expect_oscillator(0.0); }
TEST(Spring, DampedOscillatorMatchesTheAnalyticSolution) { expect_oscillator(6.0); }  // zeta = 0.1

// A spring stretched at t = 0 holds energy the run's runaway guard must allow for (it may all
// become kinetic energy): 2 m of stretch at 30 kN/m is 60 kJ on a 2 kg body, far beyond the guard's
// 3 m/s allowance (9 J); the run is physical and must complete.
TEST(Spring, StretchedAtTheStartIsNotARunaway) {
  model::Model m;
  m.gravity_I = Vec3::Zero();
  m.segments = {free_body("mass", 2.0, Vec3(2.0, 0.0, 0.0))};
  m = model::build(m);
  model::Spring s;
  s.name = "tether";
  s.end[0] = on_body(0, Vec3::Zero());
  s.end[1] = on_vehicle(Vec3::Zero());
  s.stiffness = 3e4;
  m.springs.push_back(s);
  model::finalize_elements(m);
  const sim::Result r = sim::run(m, test::tight_options(0.05, 1000.0, 1e-9), {});
  EXPECT_TRUE(r.completed()) << r.message;
}

// A strap: no force while slack, never a push, even when closing fast.
TEST(Spring, TensionOnlyNeverPushes) {
  const model::Model m = two_bodies(3000.0, 500.0, 2.0, true);  // 2 m free: slack
  model::State s = model::initial_state(m);
  const Loads slack = loads_at(m, s);
  EXPECT_EQ(slack.F[0].norm(), 0.0);
  EXPECT_EQ(slack.V, 0.0);
  const model::Model taut = two_bodies(3000.0, 500.0, 0.5, true);  // just stretched ...
  model::State closing = model::initial_state(taut);
  closing.u.segment<3>(taut.segments[0].v_index) = Vec3(50.0, 0.0, 0.0);  // ... and closing at 50 m/s
  model::Data d(taut);
  test::kinematics_at(taut, closing, d);
  dynamics::clear_loads(d);
  forces::apply_springs(taut, closing, d);
  EXPECT_GE(d.element_out[taut.springs[0].channels.force], 0.0);  // clamped at 0, not negative
}

// Undamped and tumbling: kinetic plus spring energy is constant (the integrator's error only).
TEST(Spring, ConservesEnergyInATumblingTwoBodyRun) {
  const model::Model m = two_bodies(2000.0, 0.0, 0.3);
  double E0 = -1.0, worst = 0.0;
  const sim::Result r = sim::run(m, test::tight_options(0.5, 200.0), [&](const model::State&, const model::Data& d) {
    const double E = dynamics::kinetic_energy(m, d) + forces::spring_energy(m, d);
    if (E0 < 0.0) E0 = E;
    worst = std::max(worst, std::abs(E - E0));
  });
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_GT(E0, 1.0);
  EXPECT_LT(worst, 1e-7 * E0);
}

TEST(Spring, YamlSectionChannelsAndModelJson) {
  const auto sc = scenario::load_string(R"(
duration: 0.01
occupant: {builtin: ucin-50th-male}
springs:
  - name: hand_on_wheel
    from: {segment: forearm_left, point: [0, 0, 0.17]}
    to: {vehicle: [0.25, -0.19, -0.62]}
    length: 0.0
    stiffness: 2000
    damping: 20
  - name: strap
    from: {segment: head, point: [0, 0, 0]}
    to: {segment: upper_torso, point: [0, 0, 0]}
    length: 0.4
    stiffness: 1000
    tension_only: true
)",
                                        "springs.yaml");
  ASSERT_EQ(sc.model.springs.size(), 2u);
  const auto& s = sc.model.springs[0];
  EXPECT_EQ(sc.model.segments[s.end[0].segment].name, "forearm_left");
  EXPECT_FALSE(s.end[1].on_body());
  EXPECT_EQ(s.end[1].p, Vec3(0.25, -0.19, -0.62));
  EXPECT_EQ(s.damping, 20.0);
  EXPECT_TRUE(sc.model.springs[1].tension_only);
  test::element_channel(sc.model, "spring.hand_on_wheel.length");
  test::element_channel(sc.model, "spring.strap.force");
  const int fx = test::element_channel(sc.model, "spring.strap.force_on_from.veh.x");
  EXPECT_EQ(sc.model.element_channels[fx].kind, model::ElementKind::springs);
  EXPECT_EQ(sc.model.element_channels[fx].element, 1);
  const auto g = output::geometry_json(sc.model)["springs"];
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0]["ends"][0]["segment"], "forearm_left");
  EXPECT_EQ(g[0]["ends"][1]["segment"], "vehicle");
  EXPECT_EQ(g[1]["force_channel"], "spring.strap.force");
}

}  // namespace
}  // namespace occusim
