// Joint restraints (issue 3.3): swing-twist angles against hand-computed rotations, their rate
// matrix against finite differences, the per-axis law (stops, tables, damping, friction), the
// torque direction (generalized active forces = minus the gradient of the restraint potential,
// through Kane's Eq. 18), the YAML section and its errors, and no allocation in apply.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "../support/scenario_errors.hpp"
#include "../support/alloc_counter.hpp"
#include "../support/small_models.hpp"
#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/dynamics/joint.hpp"
#include "occusim/dynamics/kane.hpp"
#include "occusim/dynamics/kinematics.hpp"
#include "occusim/forces/joint_restraint.hpp"
#include "occusim/math/rotations.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"
#include "occusim/sim/system.hpp"
#include "occusim/math/units.hpp"

namespace occusim {
namespace {

using forces::swing_twist;
using model::RestraintAxis;
using units::kPi;
using units::kRadPerDeg;

Mat3 rot(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// ---- swing-twist angles -------------------------------------------------------------------------

TEST(JointRestraint, SwingTwistOfPureRotations) {
  for (double a : {-2.5, -1.0, -0.3, 1e-7, 0.4, 1.3, 2.9}) {
    SCOPED_TRACE(a);
    // About y: flexion (the child z tips towards +x); about x: lateral; about z: twist.
    EXPECT_TRUE(swing_twist(math::rot_y(a)).angle.isApprox(Vec3(a, 0, 0), 1e-12));
    EXPECT_TRUE(swing_twist(math::rot_x(a)).angle.isApprox(Vec3(0, a, 0), 1e-12));
    EXPECT_TRUE(swing_twist(math::rot_z(a)).angle.isApprox(Vec3(0, 0, a), 1e-12));
  }
  const Vec3 z_tip = math::rot_y(0.3) * Vec3::UnitZ();
  EXPECT_GT(z_tip.x(), 0.0);  // the sign convention stated in the header
}

TEST(JointRestraint, SwingTwistOfCombinedRotations) {
  const double b = 0.7, t = 0.5;
  // Swing then twist about the child's own z: the angles are the two rotations.
  EXPECT_TRUE(swing_twist(math::rot_y(b) * math::rot_z(t)).angle.isApprox(Vec3(b, 0, t), 1e-12));
  // Twist first: Rz(t) Ry(b) = R(n, b) Rz(t) with n = Rz(t) e_y = (-sin t, cos t, 0), so the swing
  // vector is b n: flexion b cos t, lateral -b sin t, twist t.
  const Vec3 expected(b * std::cos(t), -b * std::sin(t), t);
  EXPECT_TRUE(swing_twist(math::rot_z(t) * math::rot_y(b)).angle.isApprox(expected, 1e-12));
  // A swing about an oblique horizontal axis by 100 deg, then a twist of -40 deg.
  const Vec3 n = Vec3(0.6, -0.8, 0.0);
  const Mat3 R = rot(n, 100 * kRadPerDeg) * math::rot_z(-40 * kRadPerDeg);
  EXPECT_TRUE(swing_twist(R).angle.isApprox(Vec3(-0.8, 0.6, 0) * 100 * kRadPerDeg + Vec3(0, 0, -40 * kRadPerDeg), 1e-12));
}

// Independent formulas from the quaternion q = q_swing q_twist = (a d, d b + c e, d c - b e, a e):
// swing angle 2 atan2(|(x, y)|, |(w, z)|), twist 2 atan2(z, w).
TEST(JointRestraint, SwingTwistAgreesWithTheQuaternionFormulas) {
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) {
    Quat q = Quat::UnitRandom();
    if (q.w() < 0) q.coeffs() *= -1.0;
    const auto st = swing_twist(q.toRotationMatrix());
    const double swing = 2.0 * std::atan2(std::hypot(q.x(), q.y()), std::hypot(q.w(), q.z()));
    double twist = 2.0 * std::atan2(q.z(), q.w());
    if (twist > kPi) twist -= 2 * kPi;
    if (twist <= -kPi) twist += 2 * kPi;
    EXPECT_NEAR(std::hypot(st.angle(0), st.angle(1)), swing, 1e-10);
    EXPECT_NEAR(st.angle(2), twist, 1e-10);
  }
  (void)rng;
}

// The rate matrix J of a decomposition (d(angle)/dt = J w, w the relative angular velocity in parent
// components) against central differences of its angles along w, at 100 random rotations where
// `usable` (away from the decomposition's singularity and its angle wrap).
template <class AnglesOf, class Usable>
void expect_rates_match_finite_differences(AnglesOf angles_of, Usable usable, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1e-6;
  for (int i = 0; i < 100; ++i) {
    const Mat3 R = Quat::UnitRandom().toRotationMatrix();
    if (!usable(R)) continue;
    const Vec3 w(u(rng), u(rng), u(rng));
    const Vec3 rate_fd = (angles_of(rot(w, h * w.norm()) * R).angle - angles_of(rot(w, -h * w.norm()) * R).angle) / (2 * h);
    EXPECT_LT((angles_of(R).J * w - rate_fd).norm(), 1e-6 * (1 + rate_fd.norm())) << "sample " << i;
  }
}

TEST(JointRestraint, RateMatrixMatchesFiniteDifferences) {
  expect_rates_match_finite_differences(
      swing_twist, [](const Mat3& R) { return std::acos(std::clamp(R(2, 2), -1.0, 1.0)) <= 2.8; }, 11);  // 180 deg
  // Near identity (the series branch) the rates are the angular velocity components (y, x, z).
  const Vec3 w(0.3, -0.2, 0.5);
  EXPECT_TRUE((swing_twist(math::rot_x(1e-5)).J * w).isApprox(Vec3(-0.2, 0.3, 0.5), 1e-4));
}

// ---- Cardan angles (the ISB joint coordinate system) ---------------------------------------------

// R_y(a) R_x(b) R_z(c) gives back (a, b, c) for |b| < 90 deg; each pure rotation its own angle.
TEST(JointRestraint, CardanAnglesOfComposedRotations) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> a(-3.1, 3.1), b(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Vec3 abc(a(rng), b(rng), a(rng));
    const Mat3 R = math::rot_y(abc(0)) * math::rot_x(abc(1)) * math::rot_z(abc(2));
    EXPECT_TRUE(forces::cardan_yxz(R).angle.isApprox(abc, 1e-10)) << abc.transpose();
  }
  EXPECT_TRUE(forces::cardan_yxz(math::rot_y(0.4)).angle.isApprox(Vec3(0.4, 0, 0), 1e-12));
  EXPECT_TRUE(forces::cardan_yxz(math::rot_x(0.4)).angle.isApprox(Vec3(0, 0.4, 0), 1e-12));
  EXPECT_TRUE(forces::cardan_yxz(math::rot_z(0.4)).angle.isApprox(Vec3(0, 0, 0.4), 1e-12));
}

// The flexed thigh (82 deg) abducted by a about the floating axis k = y x d reads (82 deg, a, 0)
// in Cardan angles, anatomical at any flexion; swing-twist reads it as lateral 1.445 a and a twist
// (docs/joint-restraints.md, "Known limits").
TEST(JointRestraint, CardanAnglesReadTheFlexedThighsAbduction) {
  const Mat3 flexed = math::rot_y(82 * kRadPerDeg);
  const Vec3 k = Vec3::UnitY().cross(flexed.col(2)).normalized();
  for (double a_deg : {-20.0, 5.0, 30.0}) {
    const Mat3 R = rot(k, a_deg * kRadPerDeg) * flexed;
    EXPECT_TRUE(forces::cardan_yxz(R).angle.isApprox(Vec3(82, a_deg, 0) * kRadPerDeg, 1e-12)) << a_deg;
    const Vec3 st = swing_twist(R).angle;
    EXPECT_GT(std::abs(st(1)), 1.3 * std::abs(a_deg) * kRadPerDeg) << a_deg;
    EXPECT_GT(std::abs(st(2)), 0.5 * std::abs(a_deg) * kRadPerDeg) << a_deg;
  }
  // the factors the docs quote, near the seated posture (5 deg): lateral 1.445 a, twist -0.87 a
  const Vec3 st = swing_twist(rot(k, 5 * kRadPerDeg) * flexed).angle;
  EXPECT_NEAR(st(1) / (5 * kRadPerDeg), 1.445, 0.005);
  EXPECT_NEAR(st(2) / (5 * kRadPerDeg), -0.87, 0.005);
}

TEST(JointRestraint, CardanRateMatrixMatchesFiniteDifferences) {
  const auto usable = [](const Mat3& R) {  // away from the singularity at lateral +-90 deg and the wraps
    const Vec3 a = forces::cardan_yxz(R).angle;
    return std::abs(a(1)) <= 80 * kRadPerDeg && std::abs(a(0)) <= 3.0 && std::abs(a(2)) <= 3.0;
  };
  expect_rates_match_finite_differences(forces::cardan_yxz, usable, 19);
}

// ---- the per-axis law ---------------------------------------------------------------------------

TEST(JointRestraint, StopEngagesOnlyPastItsLimits) {
  RestraintAxis ax;  // stop only
  ax.limit_lo = -20 * kRadPerDeg;
  ax.limit_hi = 50 * kRadPerDeg;
  ax.stop_stiffness = 100.0;
  ax.stop_cubic = 400.0;
  for (double a = -19.9; a < 49.9; a += 1.3) EXPECT_EQ(forces::axis_torque(ax, a * kRadPerDeg, 0.0), 0.0) << a;
  const double e = 0.1;
  EXPECT_NEAR(forces::axis_torque(ax, 50 * kRadPerDeg + e, 0.0), -(100 * e + 400 * e * e * e), 1e-12);
  EXPECT_NEAR(forces::axis_torque(ax, -20 * kRadPerDeg - e, 0.0), +(100 * e + 400 * e * e * e), 1e-12);
  EXPECT_NEAR(forces::axis_energy(ax, 50 * kRadPerDeg + e), 50 * e * e + 100 * e * e * e * e, 1e-12);
  EXPECT_EQ(forces::axis_energy(ax, 0.3), 0.0);
}

// Item 8 of issue 18: a NaN joint angle made the table's segment lookup return n - 1, so the
// slope read one element past the end of the table (found under AddressSanitizer by mutation
// fuzzing). The torque and energy are NaN (the run's NaN check stops it), and no element past the
// end is read. Fails before issue 18 (commit 63ae30c) under AddressSanitizer (`make test-sanitize`).
TEST(JointRestraint, NaNAngleOnATableReadsNoElementPastItsEnd) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const model::Table& t : {model::Table{{0.0, 0.2, 0.5}, {0.0, 1.0, 4.0}},
                                model::Table{{-0.4, 0.0, 0.2}, {-8.0, 0.0, 1.0}}}) {
    RestraintAxis ax;
    ax.table = t;
    ax.table.x.shrink_to_fit();  // exactly n elements: a read past the end is one AddressSanitizer sees
    ax.table.y.shrink_to_fit();
    EXPECT_TRUE(std::isnan(forces::axis_elastic_torque(ax, nan)));
    EXPECT_TRUE(std::isnan(forces::axis_energy(ax, nan)));
  }
}

TEST(JointRestraint, TablesOddOrTwoSidedWithTheirIntegral) {
  RestraintAxis odd;
  odd.table = {{0.0, 0.2, 0.5}, {0.0, 1.0, 4.0}};  // one-sided: E(-x) = -E(x)
  odd.neutral = 0.1;
  EXPECT_NEAR(forces::axis_torque(odd, 0.1 + 0.35, 0.0), -2.5, 1e-12);
  EXPECT_NEAR(forces::axis_torque(odd, 0.1 - 0.35, 0.0), +2.5, 1e-12);
  EXPECT_NEAR(forces::axis_torque(odd, 0.1 + 0.7, 0.0), -6.0, 1e-12);  // continued with the end slope 10
  // V(0.35) = triangle 0.5*0.2*1 + trapezoid (1 + 2.5)/2 * 0.15
  EXPECT_NEAR(forces::axis_energy(odd, 0.45), 0.1 + 0.2625, 1e-12);
  EXPECT_NEAR(forces::axis_energy(odd, -0.25), 0.1 + 0.2625, 1e-12);
  RestraintAxis two;
  two.table = {{-0.4, 0.0, 0.2}, {-8.0, 0.0, 1.0}};  // stiffer in the negative direction
  EXPECT_NEAR(forces::axis_torque(two, -0.2, 0.0), 4.0, 1e-12);
  EXPECT_NEAR(forces::axis_torque(two, 0.1, 0.0), -0.5, 1e-12);
  EXPECT_NEAR(forces::axis_energy(two, -0.2), 0.5 * 0.2 * 4.0, 1e-12);
  // -dV/da = torque, by central differences, across breakpoints and the extrapolated ends
  for (const RestraintAxis* ax : {&odd, &two})
    for (double a = -0.9; a < 0.9; a += 0.0731) {
      const double h = 1e-6;
      const double dV = (forces::axis_energy(*ax, a + h) - forces::axis_energy(*ax, a - h)) / (2 * h);
      EXPECT_NEAR(forces::axis_torque(*ax, a, 0.0), -dV, 1e-6) << a;
    }
}

TEST(JointRestraint, DampingAndFrictionOpposeTheRate) {
  RestraintAxis ax;
  ax.damping = 2.0;
  ax.friction = {0.5, 0.1};
  EXPECT_NEAR(forces::axis_torque(ax, 0.0, 1.0), -2.0 - 0.5, 1e-12);
  EXPECT_NEAR(forces::axis_torque(ax, 0.0, -1.0), +2.5, 1e-12);
  EXPECT_NEAR(forces::axis_torque(ax, 0.0, 0.05), -0.1 - 0.25, 1e-12);  // friction ramped below slip rate
  EXPECT_EQ(forces::axis_torque(ax, 0.0, 0.0), 0.0);
}

// ---- torque directions through the engine -------------------------------------------------------

RestraintAxis elastic_axis(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RestraintAxis ax;
  ax.stiffness = 5.0 + 20.0 * u(rng);
  ax.neutral = 0.4 * (u(rng) - 0.5);
  ax.limit_lo = -0.3 - 0.3 * u(rng);
  ax.limit_hi = 0.3 + 0.3 * u(rng);
  ax.stop_stiffness = 100.0 * u(rng);
  ax.stop_cubic = 300.0;
  return ax;
}

// A free root (Cardan angles), a ball child (swing-twist), a bryant and a universal child (coordinates), a revolute
// grandchild (swing-twist), each restrained on every axis with elastic laws and stops.
model::Model restrained_chain(std::mt19937& rng) {
  using model::JointType;
  model::Model spec;
  const JointType kinds[] = {JointType::Free, JointType::Ball, JointType::Bryant, JointType::Universal,
                             JointType::Revolute};
  const int parents[] = {-1, 0, 1, 0, 2};
  for (int k = 0; k < 5; ++k) {
    model::Segment s;
    s.name = "s" + std::to_string(k);
    s.parent = parents[k];
    s.joint = kinds[k];
    s.xi = Vec3(0.05 * k, -0.02, 0.2);
    s.r = Vec3(0.01, 0.03, 0.15);
    s.axis1 = Vec3(0.3, 1.0, 0.2).normalized();
    s.axis2 = Vec3(1.0, 0.0, 0.4).normalized();
    s.mass = 2.0;
    s.inertia_G = Vec3(0.02, 0.03, 0.01).asDiagonal();
    spec.segments.push_back(s);
  }
  model::Model m = model::build(spec);
  for (int k = 0; k < 5; ++k) {
    model::JointRestraint e;
    e.segment = k;
    e.name = m.segments[k].joint_name;
    const bool coords = kinds[k] == JointType::Bryant || kinds[k] == JointType::Universal;
    e.angles = coords ? model::RestraintAngles::Coordinates
                      : k == 0 ? model::RestraintAngles::Cardan : model::RestraintAngles::SwingTwist;
    e.n_axes = model::restraint_axis_count(e.angles, kinds[k]);
    for (int i = 0; i < e.n_axes; ++i) e.axis[i] = elastic_axis(rng);
    if (k == 1) {
      e.axis[0].table = {{0.0, 0.3, 1.0}, {0.0, 3.0, 20.0}};
      e.swing_stop = {0.4, 150.0, 500.0};  // a cone inside the axes' box, so that it engages
    }
    m.joint_restraints.push_back(e);
  }
  model::finalize_elements(m);
  return m;
}

double restraint_energy_at(const model::Model& m, const model::State& s, model::Data& d) {
  test::kinematics_at(m, s, d);
  return forces::joint_restraint_energy(m, s, d);
}

TEST(JointRestraint, GeneralizedForceIsMinusTheGradientOfThePotential) {
  std::mt19937 rng(3);
  const model::Model m = restrained_chain(rng);
  model::Data d(m);
  std::uniform_real_distribution<double> ang(-0.9, 0.9);
  for (int trial = 0; trial < 20; ++trial) {
    model::State s = model::initial_state(m);
    for (const auto& seg : m.segments) {  // random pose; speeds zero (no damping either way)
      if (seg.joint == model::JointType::Free || seg.joint == model::JointType::Ball) {
        const Vec3 axis(ang(rng), ang(rng), ang(rng));
        const Quat q(Eigen::AngleAxisd(ang(rng) * 2.0, axis.normalized()));
        s.q.segment<4>(seg.q_index + (seg.joint == model::JointType::Free ? 3 : 0)) << q.w(), q.x(), q.y(), q.z();
      } else {
        for (int i = 0; i < seg.nq; ++i) s.q(seg.q_index + i) = ang(rng);
      }
    }
    // F_p from the applied couples (Kane's Eq. 18)
    restraint_energy_at(m, s, d);
    dynamics::clear_loads(d);
    forces::apply_joint_restraints(m, s, d);
    dynamics::partial_velocities(m, s, d);
    dynamics::kane_equations(m, d);
    const VecX F = d.generalized_active;
    // -dV/dt along each unit speed, with q moved along q_dot = N(q) e_p by central differences
    for (int p = 0; p < m.nv; ++p) {
      model::State sp = s;
      sp.u.setZero();
      sp.u(p) = 1.0;
      dynamics::calc_qdot(m, sp, d);
      const VecX qdot = d.qdot;
      const double h = 1e-6;
      model::State a = s, b = s;
      a.q += h * qdot;
      b.q -= h * qdot;
      const double dVdt = (restraint_energy_at(m, a, d) - restraint_energy_at(m, b, d)) / (2 * h);
      EXPECT_NEAR(F(p), -dVdt, 1e-5 * (1.0 + std::abs(dVdt))) << "trial " << trial << " speed " << p;
    }
  }
}

// ---- apply --------------------------------------------------------------------------------------

// One body on a ball joint at the vehicle origin, with one restraint.
model::Model pendulum(const model::JointRestraint& e) {
  model::Model spec;
  model::Segment b;
  b.name = "bob";
  b.joint_name = "pivot";
  b.joint = model::JointType::Ball;
  b.r = Vec3(0.0, 0.0, 0.3);
  b.mass = 2.0;
  b.inertia_G = Vec3(0.03, 0.04, 0.01).asDiagonal();
  spec.segments.push_back(b);
  model::Model m = model::build(spec);
  m.joint_restraints.push_back(e);
  model::finalize_elements(m);
  return m;
}

TEST(JointRestraint, ChannelsAndTheCoupleOnTheChild) {
  model::JointRestraint e;
  e.name = "pivot";
  e.segment = 0;
  e.axis[0].stiffness = 10.0;  // flexion
  e.axis[1].stiffness = 20.0;  // lateral
  e.axis[2].stiffness = 30.0;  // twist
  const model::Model m = pendulum(e);
  ASSERT_EQ(m.element_channels.size(), 6u);
  EXPECT_EQ(m.element_channels[0].name, "joint_restraint.pivot.flexion.angle");
  EXPECT_EQ(m.element_channels[0].unit, "deg");
  EXPECT_EQ(m.element_channels[1].name, "joint_restraint.pivot.flexion.torque");
  EXPECT_EQ(m.element_channels[1].unit, "N m");
  EXPECT_EQ(m.element_channels[3].name, "joint_restraint.pivot.lateral.torque");
  EXPECT_EQ(m.element_channels[4].name, "joint_restraint.pivot.twist.angle");
  model::Data d(m);
  model::State s = model::initial_state(m);
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 about = axis == 0 ? Vec3::UnitY() : axis == 1 ? Vec3::UnitX() : Vec3::UnitZ();
    const Quat q(Eigen::AngleAxisd(0.5, about));
    s.q << q.w(), q.x(), q.y(), q.z();
    restraint_energy_at(m, s, d);
    dynamics::clear_loads(d);
    forces::apply_joint_restraints(m, s, d);
    const double k = 10.0 * (axis + 1);
    EXPECT_NEAR(d.element_out(2 * axis), 0.5 / kRadPerDeg, 1e-9);
    EXPECT_NEAR(d.element_out(2 * axis + 1), -k * 0.5, 1e-9);
    // a single-axis rotation: the couple is the axis torque about that (fixed) axis
    EXPECT_TRUE(d.seg[0].M.isApprox(-k * 0.5 * about, 1e-12)) << d.seg[0].M.transpose();
  }
}

// The pendulum with a restraint "pivot" that exerts nothing (no stiffness, damping or stops):
// for the checks of its angles and of the run's warnings.
model::Model idle_pivot() {
  model::JointRestraint e;
  e.name = "pivot";
  e.segment = 0;
  return pendulum(e);
}

// The swing angle is the angle between the child's and the parent's z axes, whatever the swing
// axis (in the parent's xy plane) and the twist about the child's z.
TEST(JointRestraint, SwingIsTheAngleBetweenTheZAxes) {
  const model::Model m = idle_pivot();
  model::Data d(m);
  model::State s = model::initial_state(m);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int trial = 0; trial < 50; ++trial) {
    const double theta = angle(rng), phi = 2.0 * angle(rng), psi = 2.0 * angle(rng) - kPi;
    const Quat q = Quat(Eigen::AngleAxisd(theta, Vec3(std::cos(phi), std::sin(phi), 0.0))) *
                   Quat(Eigen::AngleAxisd(psi, Vec3::UnitZ()));
    s.q << q.w(), q.x(), q.y(), q.z();
    restraint_energy_at(m, s, d);  // kinematics
    EXPECT_NEAR(forces::restraint_swing(m, d, m.joint_restraints[0]), theta, 1e-9) << "trial " << trial;
  }
}

// A body spinning freely about the pivot's y axis (no gravity, no restraint torque): its swing is
// theta0 + omega t, so it passes 175 deg, 5 deg from the swing-twist singularity, at
// t* = (175 deg - theta0) / omega. The run warns once, at the first output sample after t*, even
// though the body goes on through 180 deg; a body that stays below 175 deg gives no warning.
TEST(JointRestraint, SwingNearItsSingularityIsWarnedOnceWithItsTime) {
  model::Model m = idle_pivot();
  m.gravity_I.setZero();
  const auto spin = [&](double theta0_deg, double omega, double duration) {
    model::State s = model::initial_state(m);
    const Quat q(Eigen::AngleAxisd(theta0_deg * kRadPerDeg, Vec3::UnitY()));
    s.q << q.w(), q.x(), q.y(), q.z();
    s.u << 0.0, omega, 0.0;
    sim::Options o;
    o.duration = duration;
    o.output_rate = 10000.0;
    o.rtol = 1e-10;
    return sim::run(m, s, o, nullptr);
  };
  const sim::Result through = spin(170.0, 2.0, 0.1);  // reaches 181.5 deg
  ASSERT_TRUE(through.completed()) << through.message;
  ASSERT_EQ(through.warnings.size(), 1u);
  const double t_star = 5.0 * kRadPerDeg / 2.0;  // 0.04363 s: the first sample after it is 0.0437 s
  EXPECT_GT(0.0437, t_star);
  EXPECT_LT(0.0436, t_star);
  EXPECT_EQ(through.warnings[0].rfind("joint restraint \"pivot\": swing 175 deg at t = 0.0437 s, within 5 deg", 0), 0u)
      << through.warnings[0];
  const sim::Result below = spin(160.0, 1.0, 0.2);  // reaches 171.5 deg
  ASSERT_TRUE(below.completed()) << below.message;
  EXPECT_TRUE(below.warnings.empty()) << below.warnings.front();
}

// A body spinning about the pivot's x axis (no gravity, no torque) passes a Cardan lateral angle of
// 85 deg at t* = 85 deg / omega: the run warns once, at the first sample after t*.
TEST(JointRestraint, CardanSingularityIsWarnedOnceWithItsTime) {
  model::JointRestraint e;
  e.name = "pivot";
  e.segment = 0;
  e.angles = model::RestraintAngles::Cardan;
  model::Model m = pendulum(e);
  m.gravity_I.setZero();
  model::State s = model::initial_state(m);
  s.u << 1.0, 0.0, 0.0;
  sim::Options o;
  o.duration = 1.6;
  o.output_rate = 10000.0;
  o.rtol = 1e-10;
  const sim::Result r = sim::run(m, s, o, nullptr);
  ASSERT_TRUE(r.completed()) << r.message;
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].rfind("joint restraint \"pivot\": Cardan lateral angle 85 deg at t = 1.484 s", 0), 0u)
      << r.warnings[0];
}

// The message of a step-size failure of the pendulum m turned by `angle_deg` about its x axis, with
// element channel `at_fault` (a torque) the largest force.
std::string failure_message_turned_about_x(const model::Model& m, double angle_deg, int at_fault) {
  model::Data d(m);
  model::State s = model::initial_state(m);
  sim::Result r;
  r.outcome = sim::Outcome::StepTooSmall;
  r.t_end = 0.1;
  const Quat q(Eigen::AngleAxisd(angle_deg * kRadPerDeg, Vec3::UnitX()));
  s.q << q.w(), q.x(), q.y(), q.z();
  restraint_energy_at(m, s, d);
  d.element_out.setZero();
  d.element_out(at_fault) = 5000.0;
  return sim::diagnose_failure(m, d, sim::EnergyGuard{}, r);
}

// A failed run whose force element at fault is a joint restraint swung near its singularity says
// so in its hint, instead of the generic "stiffness or damping too high for the step".
TEST(JointRestraint, FailureNearTheSwingSingularityIsNamedInTheHint) {
  const model::Model m = idle_pivot();
  for (const double swing_deg : {178.0, 90.0}) {
    const std::string msg = failure_message_turned_about_x(m, swing_deg, 1);  // the flexion torque
    EXPECT_NE(msg.find("joint_restraint.pivot.flexion.torque"), std::string::npos) << msg;
    const bool near = swing_deg > 175.0;
    EXPECT_EQ(msg.find("swing-twist singularity") != std::string::npos, near) << msg;
    EXPECT_EQ(msg.find("stiffness or damping too high") != std::string::npos, !near) << msg;
  }
}

// ---- the cone stop on the swing ------------------------------------------------------------------

// A swing of theta about the axis (cos phi, sin phi, 0) of the parent, then a twist psi.
Quat swing_about(double theta, double phi, double psi = 0.0) {
  return Quat(Eigen::AngleAxisd(theta, Vec3(std::cos(phi), std::sin(phi), 0.0))) * Quat(Eigen::AngleAxisd(psi, Vec3::UnitZ()));
}

// The cone stop bounds the swing theta = |s| = hypot(flexion, lateral) whatever its direction: beyond
// the limit by e it stores 1/2 k e^2 + 1/4 k_c e^4 and its torque, -(k e + k_c e^3), acts along the
// swing: on the flexion and lateral angles in proportion to them. Inside the cone it exerts nothing.
TEST(JointRestraint, SwingStopActsAlongTheSwingBeyondItsCone) {
  model::JointRestraint e;
  e.name = "pivot";
  e.segment = 0;
  e.swing_stop = {60 * kRadPerDeg, 100.0, 400.0};
  const model::Model m = pendulum(e);
  model::Data d(m);
  model::State s = model::initial_state(m);
  for (const double phi : {0.0, 0.7, 2.0, -2.6}) {
    for (const double theta_deg : {30.0, 59.9, 75.0, 120.0}) {
      const double theta = theta_deg * kRadPerDeg, psi = 0.3;
      const Quat q = swing_about(theta, phi, psi);
      s.q << q.w(), q.x(), q.y(), q.z();
      const double V = restraint_energy_at(m, s, d);
      dynamics::clear_loads(d);
      forces::apply_joint_restraints(m, s, d);
      const double flexion = d.element_out(0) * kRadPerDeg, lateral = d.element_out(2) * kRadPerDeg;
      EXPECT_NEAR(std::hypot(flexion, lateral), theta, 1e-9);
      const double ex = std::max(0.0, theta - 60 * kRadPerDeg);
      const double S = 100.0 * ex + 400.0 * ex * ex * ex;
      EXPECT_NEAR(d.element_out(1), -S * flexion / theta, 1e-9) << phi << " " << theta_deg;
      EXPECT_NEAR(d.element_out(3), -S * lateral / theta, 1e-9) << phi << " " << theta_deg;
      EXPECT_EQ(d.element_out(5), 0.0);  // nothing on the twist
      EXPECT_NEAR(V, 50.0 * ex * ex + 100.0 * ex * ex * ex * ex, 1e-12);
      // the couple turns the child back about the swing axis n (parent = inertial axes here)
      const Vec3 n(std::cos(phi), std::sin(phi), 0.0);
      EXPECT_NEAR(d.seg[0].M.dot(n), -S, 1e-9 * (1.0 + S)) << phi << " " << theta_deg;
    }
  }
}

// Per-axis limits form a box in (flexion, lateral): a limb flung diagonally passes both at once
// while its swing, the hypotenuse, reaches the swing-twist singularity at 180 deg (which the run
// warns of); a cone stop at the box's own limit holds it. No gravity; a body spun at 8 rad/s about
// the diagonal axis (1, 1, 0)/sqrt 2 from rest, with stops of 150 deg on each axis.
TEST(JointRestraint, SwingStopHoldsALimbFlungBetweenItsAxisLimits) {
  const auto fling = [](bool cone) {
    model::JointRestraint e;
    e.name = "pivot";
    e.segment = 0;
    for (int i = 0; i < 2; ++i) {
      e.axis[static_cast<std::size_t>(i)].limit_lo = -150 * kRadPerDeg;
      e.axis[static_cast<std::size_t>(i)].limit_hi = 150 * kRadPerDeg;
      e.axis[static_cast<std::size_t>(i)].stop_stiffness = 60.0;
      e.axis[static_cast<std::size_t>(i)].stop_cubic = 2000.0;
    }
    if (cone) e.swing_stop = {150 * kRadPerDeg, 60.0, 2000.0};
    model::Model m = pendulum(e);
    m.gravity_I.setZero();
    model::State s = model::initial_state(m);
    s.u << 8.0 / std::sqrt(2.0), 8.0 / std::sqrt(2.0), 0.0;
    sim::Options o;
    o.duration = 0.6;
    o.output_rate = 2000.0;
    o.rtol = 1e-9;
    const int flex = test::element_channel(m, "joint_restraint.pivot.flexion.angle");
    const int lat = test::element_channel(m, "joint_restraint.pivot.lateral.angle");
    double max_swing = 0.0;  // [deg]
    const sim::Result r = sim::run(m, s, o, [&](const model::State&, const model::Data& d) {
      max_swing = std::max(max_swing, std::hypot(d.element_out(flex), d.element_out(lat)));
    });
    return std::pair{r, max_swing};
  };
  const auto [boxed, boxed_max] = fling(false);
  EXPECT_FALSE(boxed.warnings.empty());  // through the box's corner, towards 180 deg
  EXPECT_GT(boxed_max, 175.0);
  const auto [coned, coned_max] = fling(true);
  ASSERT_TRUE(coned.completed()) << coned.message;
  EXPECT_TRUE(coned.warnings.empty()) << coned.warnings.front();
  EXPECT_LT(coned_max, 172.0);
  EXPECT_GT(coned_max, 150.0);  // it did reach the cone
}

// The same for a Cardan restraint whose lateral angle came within 5 deg of +-90 deg.
TEST(JointRestraint, FailureNearTheCardanSingularityIsNamedInTheHint) {
  model::JointRestraint e;
  e.name = "pivot";
  e.segment = 0;
  e.angles = model::RestraintAngles::Cardan;
  const model::Model m = pendulum(e);
  for (const double lateral_deg : {88.0, 30.0}) {
    const std::string msg = failure_message_turned_about_x(m, lateral_deg, 3);  // the lateral torque
    EXPECT_NE(msg.find("joint_restraint.pivot.lateral.torque"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("Cardan lateral angle came within 5 deg") != std::string::npos, lateral_deg > 85.0) << msg;
  }
}

TEST(JointRestraint, ApplyAllocatesNothing) {
  OCCUSIM_REQUIRE_ALLOCATION_COUNTER();
  std::mt19937 rng(9);
  const model::Model m = restrained_chain(rng);
  model::Data d(m);
  model::State s = model::initial_state(m);
  s.u.setRandom();
  restraint_energy_at(m, s, d);
  test::AllocationScope scope;
  forces::apply_joint_restraints(m, s, d);
  const double V = forces::joint_restraint_energy(m, s, d);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_GT(V, 0.0);
}

// ---- YAML ---------------------------------------------------------------------------------------

scenario::Scenario load(const std::string& text) { return scenario::load_string(text, "jr.yaml"); }

// The built-in occupant alone, with its default restraints.
scenario::Scenario builtin_occupant() { return load("duration: 0.1\noccupant: {builtin: ucin-50th-male}\n"); }

using test::errors_of;

using test::find_restraint;

TEST(JointRestraint, BuiltinOccupantComesWithItsDefaults) {
  const auto sc = builtin_occupant();
  const model::Model& m = sc.model;
  ASSERT_EQ(m.joint_restraints.size(), 11u);  // every joint but the free pelvis
  const auto* head = find_restraint(m, "head_neck");
  ASSERT_NE(head, nullptr);
  EXPECT_EQ(head->segment, m.find_segment("head"));
  // `hold`: extended beyond the seated posture's -10 deg, so that the spring holds the head up
  EXPECT_GT(head->axis[0].neutral, -10 * kRadPerDeg);
  EXPECT_LT(head->axis[0].neutral, -5 * kRadPerDeg);
  EXPECT_NEAR(head->axis[0].limit_lo, -32 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(head->axis[0].limit_hi, 25 * kRadPerDeg, 1e-12);
  EXPECT_FALSE(head->axis[0].table.x.empty());  // the NBDL calibration's stiffening law
  EXPECT_DOUBLE_EQ(head->axis[1].stiffness, 25.0);
  EXPECT_DOUBLE_EQ(head->axis[2].stop_cubic, 2610.0);
  const auto& ch = m.element_channels[static_cast<std::size_t>(head->channel_offset)];
  EXPECT_EQ(ch.name, "joint_restraint.head_neck.flexion.angle");
  // The elbows are universal joints restrained on their coordinates (flexion, pronation), held
  // (`hold`) in the seated posture of 49.12 deg of flexion: the neutral lies further in flexion, so
  // that the spring holds the forearm up; pronation carries no gravity moment and stays relaxed.
  const auto* elbow = find_restraint(m, "elbow_left");
  ASSERT_NE(elbow, nullptr);
  EXPECT_EQ(elbow->angles, model::RestraintAngles::Coordinates);
  EXPECT_EQ(elbow->n_axes, 2);
  EXPECT_GT(elbow->axis[0].neutral, 49.12 * kRadPerDeg);
  EXPECT_LT(elbow->axis[0].neutral, 60.0 * kRadPerDeg);
  EXPECT_NEAR(std::abs(elbow->axis[1].neutral), 15.96 * kRadPerDeg, 1e-9);
  EXPECT_EQ(m.element_channels[static_cast<std::size_t>(elbow->channel_offset)].name,
            "joint_restraint.elbow_left.angle1.angle");
}

// The seated forearm is where docs/occupant.md puts it: relative to the upper torso, the upper arm
// Ry(10 deg) and then the forearm Rx(-+12 deg) Ry(48 deg) (the posture of the former ball elbow,
// with the hands on the thighs). The universal elbow (flexion, then pronation) reaches it with the
// upper arm's medial rotation; the YAML's rounded angles match within 0.01 deg.
TEST(JointRestraint, BuiltinSeatedForearmsLieOnTheThighsAsDocumented) {
  const auto sc = builtin_occupant();
  const model::Model& m = sc.model;
  model::Data d(m);
  const model::State s = model::initial_state(m);
  test::kinematics_at(m, s, d);
  const Mat3 R_torso = d.seg[static_cast<std::size_t>(m.find_segment("upper_torso"))].R_IK;
  for (const auto& [name, sign] : {std::pair{"forearm_left", -1.0}, std::pair{"forearm_right", 1.0}}) {
    const Mat3 R_fore = d.seg[static_cast<std::size_t>(m.find_segment(name))].R_IK;
    const Mat3 expected = math::bryant_matrix(0, 10 * kRadPerDeg, 0) * math::bryant_matrix(sign * 12 * kRadPerDeg, 48 * kRadPerDeg, 0);
    const Eigen::AngleAxisd error(Mat3(expected.transpose() * R_torso.transpose() * R_fore));
    EXPECT_LT(error.angle(), 0.01 * kRadPerDeg) << name;
  }
}

// The built-in hips and knees carry the passive moments of Riener & Edrich (1999) about the seated
// posture (docs/joint-restraints.md [RE]): the published double-exponential fits, written out here
// (angles in deg, N m), evaluated with the other joint at its seated angle and shifted to zero at
// the seated posture, match the occupant's elastic torque at 2.5-deg steps through the range of
// motion within 2 % + 0.05 N m (the table's rounding and its linear interpolation between nodes).
double riener_edrich_hip(double th, double tk) {
  return std::exp(1.4655 - 0.0034 * tk - 0.0750 * th) - std::exp(1.3403 - 0.0226 * tk + 0.0305 * th) + 8.072;
}
double riener_edrich_knee(double tk, double th) {
  return std::exp(1.800 - 0.0352 * tk + 0.0217 * th) - std::exp(-3.971 + 0.0495 * tk - 0.0128 * th) - 4.820 +
         std::exp(2.220 - 0.150 * tk);
}

TEST(JointRestraint, BuiltinHipsAndKneesFollowRienerEdrich) {
  const auto sc = builtin_occupant();
  const double hip0 = 82.0, knee0 = 70.0;  // the seated posture's hip and knee flexion [deg]
  for (const char* side : {"hip_left", "hip_right"}) {
    const auto& ax = find_restraint(sc.model, side)->axis[0];
    EXPECT_NEAR(ax.neutral, hip0 * kRadPerDeg, 1e-9);
    for (double th = -30.0; th <= 125.0; th += 2.5) {
      // occusim's generalized torque on + flexion = the moment towards flexion, relative to the seated one
      const double expected = riener_edrich_hip(th, knee0) - riener_edrich_hip(hip0, knee0);
      EXPECT_NEAR(forces::axis_elastic_torque(ax, th * kRadPerDeg), expected, 0.02 * std::abs(expected) + 0.05)
          << side << " at " << th << " deg";
    }
  }
  for (const char* side : {"knee_left", "knee_right"}) {
    const auto& ax = find_restraint(sc.model, side)->axis[0];
    EXPECT_NEAR(ax.neutral, -knee0 * kRadPerDeg, 1e-9);  // the + axis is knee extension
    for (double tk = 0.0; tk <= 140.0; tk += 2.5) {
      // a moment towards knee flexion is a negative torque on the (extension) axis
      const double expected = -(riener_edrich_knee(tk, hip0) - riener_edrich_knee(knee0, hip0));
      EXPECT_NEAR(forces::axis_elastic_torque(ax, -tk * kRadPerDeg), expected, 0.02 * std::abs(expected) + 0.05)
          << side << " at " << tk << " deg flexion";
    }
  }
}

// The built-in linear defaults that come from measurements (docs/joint-restraints.md), recomputed
// here from the published figures: Louie & Mote (1987) 0.16 N m/deg; Heesterbeek et al. (2008) 15 N m
// at 2.3 and 2.8 deg; Kosmopoulos et al. (2012) 17.4 and 20.3 N m/rad; Cholewicki et al. (2000)'s
// ratio of lateral to flexion stiffness;
// van der Kooij et al. (2022) hip 1.9-4.6 and knee 0.02-0.14 N m s/rad (the middle); Bishop et al.
// (1994) 13 N m/rad and De Boe et al. (2016) 0.07 N m/deg for the neck, two joints in series
// (lateral bending, twist; the neck's flexion is the NBDL calibration, tests/validation/nbdl_test.cpp);
// Davidson & Charles (2017) for the shoulders' minor axes and pronation; Leite et al. (2012) and
// Carvalhais et al. (2011) for hip rotation.
TEST(JointRestraint, BuiltinMeasuredDefaultsFollowTheirSources) {
  const auto sc = builtin_occupant();
  const model::Model& m = sc.model;
  EXPECT_NEAR(find_restraint(m, "lumbar")->axis[2].stiffness, 0.5 * (17.4 + 20.3), 0.5);
  // Cholewicki et al. (2000), with tone: lateral bending (left 1180, right 1191 N m/rad) about as
  // stiff as flexion (1253); their ratio scales the lumbar flexion default (van Drunen et al. 2015)
  const auto& lumbar = find_restraint(m, "lumbar")->axis;
  EXPECT_NEAR(lumbar[1].stiffness, lumbar[0].stiffness * 0.5 * (1180.0 + 1191.0) / 1253.0, 0.5);
  for (const char* side : {"knee_left", "knee_right"}) {
    const auto& knee = find_restraint(m, side)->axis;
    EXPECT_NEAR(knee[2].stiffness, 0.16 / kRadPerDeg, 0.05) << side;
    EXPECT_NEAR(knee[0].damping, 0.5 * (0.02 + 0.14), 1e-9) << side;
    EXPECT_EQ(knee[1].damping, 3.6) << side;  // Zhang & Wang 2001, relaxed abduction-adduction
    // Heesterbeek et al. 2008: 15 N m opens the extended knee 2.3 deg in valgus, 2.8 in varus
    EXPECT_NEAR(knee[1].stiffness, 15.0 / (0.5 * (2.3 + 2.8) * kRadPerDeg), 0.5) << side;
  }
  for (const char* side : {"hip_left", "hip_right"})
    EXPECT_NEAR(find_restraint(m, side)->axis[0].damping, 0.5 * (1.9 + 4.6), 0.06) << side;
  // Gomi & Osu 1998: stiffness and viscosity rise with the torque a joint holds. Elbow (Tables 2 and
  // 3): K = 8.67 + 6.18 |tau| N m/rad, B = 0.76 (the two subjects' intercepts 0.97 and 0.55) + 0.185
  // |tau| (their slopes 0.18-0.19); shoulder: K = 10.80 + 3.18 |tau|, B rising 0.095 per N m (0.09-
  // 0.10) from Lipps et al. 2020's at-rest 0.46. tau is the gravity moment the flexion axis holds in
  // the seated posture (`neutral_deg: hold`), from the model's masses.
  model::Data d(m);
  const model::State s = model::initial_state(m);
  test::kinematics_at(m, s, d);
  for (const char* side : {"elbow_left", "elbow_right"}) {
    const auto* elbow = find_restraint(m, side);
    const double held = std::abs(forces::gravity_holding_torque(m, d, *elbow)(0));
    EXPECT_NEAR(held, 3.26, 0.01) << side;  // the figure the docs quote
    EXPECT_NEAR(elbow->axis[0].stiffness, 8.67 + 6.18 * held, 0.05) << side;
    EXPECT_NEAR(elbow->axis[0].damping, 0.5 * (0.97 + 0.55) + 0.185 * held, 0.005) << side;
  }
  for (const char* side : {"shoulder_left", "shoulder_right"}) {  // Lipps et al. 2020, Table 2, at rest
    const auto* shoulder = find_restraint(m, side);
    const double held = std::abs(forces::gravity_holding_torque(m, d, *shoulder)(0));
    EXPECT_NEAR(held, 7.26, 0.01) << side;
    EXPECT_NEAR(shoulder->axis[0].stiffness, 10.80 + 3.18 * held, 0.05) << side;
    EXPECT_NEAR(shoulder->axis[0].damping, 0.46 + 0.095 * held, 0.005) << side;  // swept forward and back in the level plane
    EXPECT_EQ(shoulder->axis[1].damping, 0.61) << side;  // raising and lowering
    EXPECT_EQ(shoulder->axis[2].damping, 0.33) << side;  // turning about the upper arm
  }
  // The two neck joints in series (flexion: NBDL): lateral, Bishop et al. 1994's ~13 N m/rad; twist,
  // De Boe et al. 2016's 0.07 N m/deg, split so that each joint turns in proportion to its range
  const auto& lower = find_restraint(m, "lower_neck")->axis;
  const auto& upper = find_restraint(m, "head_neck")->axis;
  const auto series = [](double a, double b) { return 1.0 / (1.0 / a + 1.0 / b); };
  EXPECT_NEAR(series(lower[1].stiffness, upper[1].stiffness), 13.0, 0.6);
  EXPECT_NEAR(series(lower[2].stiffness, upper[2].stiffness), 0.07 / kRadPerDeg, 0.01);
  EXPECT_NEAR(lower[2].stiffness / upper[2].stiffness, upper[2].limit_hi / lower[2].limit_hi, 0.002);
  // Davidson & Charles 2017: shoulder ab/adduction 5.468 and rotation 7.486, forearm pronation
  // 0.756 N m/rad with their proportional damping 0.028 s x stiffness
  for (const char* side : {"shoulder_left", "shoulder_right"}) {
    EXPECT_NEAR(find_restraint(m, side)->axis[1].stiffness, 5.468, 0.005) << side;
    EXPECT_NEAR(find_restraint(m, side)->axis[2].stiffness, 7.486, 0.005) << side;
  }
  for (const char* side : {"elbow_left", "elbow_right"}) {
    const auto& pronation = find_restraint(m, side)->axis[1];
    EXPECT_EQ(pronation.stiffness, 0.756) << side;
    EXPECT_NEAR(pronation.damping, 0.028 * 0.756, 0.0005) << side;
  }
  // hip rotation: the mean of Leite et al. 2012 (10.1) and Carvalhais et al. 2011 (5.6 N m/rad);
  // van der Kooij et al.'s hip damping on all three axes
  for (const char* side : {"hip_left", "hip_right"}) {
    const auto& hip = find_restraint(m, side)->axis;
    EXPECT_NEAR(hip[2].stiffness, 0.5 * (10.1 + 5.6), 1e-9) << side;
    EXPECT_EQ(hip[1].damping, hip[0].damping) << side;
    EXPECT_EQ(hip[2].damping, hip[0].damping) << side;
  }
}

// The built-in hips' ab/adduction follows the passive moment of Amankwah, Triolo & Kirsch (2004),
// J Rehabil Res Dev 41:15 (able-bodied fit; angles in deg, the abducting moment in N m), written out
// here, at the seated hip flexion of 82 deg and shifted to zero at the seated posture (abduction 0),
// over the range they measured (3 deg adduction to 35 deg abduction). Anatomical abduction of the
// flexed thigh is a rotation about the floating axis k = y x d (the pelvis's y, the thigh's axis d;
// ISB's joint coordinate system): the test poses each thigh so, from its seated pose, and takes the
// moment about k of all of the hip restraint's torques, which must reproduce the formula within
// 2 % + 0.05 N m (the table's rounding and interpolation). The hips' Cardan angles read the pose as
// pure abduction; with swing-twist angles it would read as 1.445 x as much lateral angle plus a
// twist, and the moment would be about twice as large.
double amankwah_abducting(double ab, double fl) {
  const double r = kPi / 180.0;
  return 16.0 * std::exp((-4.5 * ab - 0.27 * fl) * r) - 4.8 * std::exp((2.3 * ab - 0.021 * fl) * r);
}

// The moment [N m] about the floating axis k = y x d of restraint e (all its axes), with the child
// posed from R_flexed (a flexion about the parent's y; d its z axis) by `angle` [rad] about +k.
double moment_about_floating_axis(const model::Model& m, const model::JointRestraint& e, const Mat3& R_flexed,
                                  double angle) {
  const Vec3 k_P = Vec3::UnitY().cross(R_flexed.col(2)).normalized();
  const model::Segment& child = m.segments[static_cast<std::size_t>(e.segment)];
  model::Data d(m);
  model::State s = model::initial_state(m);
  const Quat q(rot(k_P, angle) * R_flexed);
  s.q.segment<4>(child.q_index) << q.w(), q.x(), q.y(), q.z();
  test::kinematics_at(m, s, d);
  const Mat3& R_IP = d.seg[static_cast<std::size_t>(child.parent)].R_IK;
  return (R_IP.transpose() * forces::joint_restraint_couple(m, s, d, e)).dot(k_P);
}

TEST(JointRestraint, BuiltinHipAbductionFollowsAmankwah) {
  const auto sc = builtin_occupant();
  const model::Model& m = sc.model;
  for (const auto& [side, left] : {std::pair{"hip_left", true}, std::pair{"hip_right", false}}) {
    const model::JointRestraint& hip = *find_restraint(m, side);
    EXPECT_EQ(hip.angles, model::RestraintAngles::Cardan) << side;
    const Mat3 R_seated = rot(Vec3::UnitY(), 82.0 * kRadPerDeg);  // the seated thigh, pelvis axes
    const double sign = left ? 1.0 : -1.0;  // +k abducts the left thigh, -k the right one
    for (double ab = -3.0; ab <= 35.0; ab += 1.0) {
      const double towards_abduction = sign * moment_about_floating_axis(m, hip, R_seated, sign * ab * kRadPerDeg);
      const double expected = amankwah_abducting(ab, 82.0) - amankwah_abducting(0.0, 82.0);
      EXPECT_NEAR(towards_abduction, expected, 0.02 * std::abs(expected) + 0.05) << side << " at " << ab << " deg abduction";
    }
  }
}

// The built-in knees' varus/valgus (Heesterbeek et al. 2008: 15 N m opens the extended knee by 2.55
// deg on average) acts on the anatomical angle of the knee flexed 70 deg: the leg posed by a
// rotation b about the floating axis k = y x d (d the leg's axis) is resisted by 15 N m / 2.55 deg
// x b about k, whole restraint, inside the +-6 deg range. (Swing-twist angles would read 1.30 b.)
TEST(JointRestraint, BuiltinKneeVarusValgusActsOnTheFlexedKneesAnatomicalAngle) {
  const auto sc = builtin_occupant();
  const model::Model& m = sc.model;
  const double k_He = 15.0 / (0.5 * (2.3 + 2.8) * kRadPerDeg);
  for (const char* side : {"knee_left", "knee_right"}) {
    const model::JointRestraint& knee = *find_restraint(m, side);
    const Mat3 R_seated = rot(Vec3::UnitY(), -70.0 * kRadPerDeg);
    for (double b_deg : {-5.0, -2.0, 3.0, 5.5}) {
      const double about_k = moment_about_floating_axis(m, knee, R_seated, b_deg * kRadPerDeg);
      EXPECT_NEAR(about_k, -k_He * b_deg * kRadPerDeg, 0.01 * k_He * std::abs(b_deg) * kRadPerDeg) << side << " " << b_deg;
    }
  }
}

// A scenario item for a built-in Cardan joint keeps its angles; `angles: swing_twist` starts it anew.
TEST(JointRestraint, ScenarioItemsKeepOrResetTheBuiltinCardanAngles) {
  const auto sc = load(R"(
duration: 0.1
occupant: {builtin: ucin-50th-male}
joint_restraints:
  - {joint: hip_left, damping: 1.0}
  - {joint: hip_right, angles: swing_twist, lateral: {stiffness: 5}}
)");
  const auto* left = find_restraint(sc.model, "hip_left");
  EXPECT_EQ(left->angles, model::RestraintAngles::Cardan);
  EXPECT_FALSE(left->axis[1].table.x.empty());  // the built-in table, kept
  const auto* right = find_restraint(sc.model, "hip_right");
  EXPECT_EQ(right->angles, model::RestraintAngles::SwingTwist);
  EXPECT_TRUE(right->axis[0].table.x.empty());  // started anew: no built-in flexion table
  EXPECT_EQ(right->axis[1].stiffness, 5.0);
}

// Whether segment k is `top` or carried by it (top is on k's chain from the root).
bool carried_by(const model::Model& m, std::size_t k, int top) {
  const auto& chain = m.segments[k].chain;
  return std::find(chain.begin(), chain.end(), top) != chain.end();
}

// Largest gravity moment M g |c| [N m] of the chain from segment `child` down the tree about its
// joint: M the chain's mass, c its mass centre from the joint, in the standing zero posture (every
// joint at zero rotation), from the model's masses and geometry alone.
double gravity_gradient(const model::Model& m, const std::string& child) {
  model::State s = model::initial_state(m);
  for (const auto& seg : m.segments) {
    if (seg.joint == model::JointType::Free) s.q.segment<4>(seg.q_index + 3) << 1, 0, 0, 0;
    else if (seg.joint == model::JointType::Ball) s.q.segment<4>(seg.q_index) << 1, 0, 0, 0;
    else s.q.segment(seg.q_index, seg.nq).setZero();
  }
  model::Data d(m);
  test::kinematics_at(m, s, d);
  const int top = m.find_segment(child);
  double mass = 0.0;
  Vec3 moment = Vec3::Zero();
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    if (!carried_by(m, k, top)) continue;
    mass += m.segments[k].mass;
    moment += m.segments[k].mass * d.seg[k].p_IG;
  }
  const double arm = (moment / mass - d.seg[static_cast<std::size_t>(top)].p_IO).norm();
  return mass * units::kStandardGravity * arm;
}

// The lumbar joint's flexion and lateral stiffness stand in for muscle tone (docs/joint-restraints.md):
// they must exceed the gravity gradient M g |c| of the upper body above the joint (all segments
// from upper_torso down the tree, in the standing zero posture), or an upright torso tips over.
// The measured passive values (Dolan et al. 1994: 60; Gombatto, via Watt et al. 2022: 13 N m/rad)
// do not, which is why they are not the defaults.
TEST(JointRestraint, BuiltinLumbarHoldsTheUpperBodyAgainstGravity) {
  const auto sc = builtin_occupant();
  const model::Model& m = sc.model;
  const double gradient = gravity_gradient(m, "upper_torso");
  EXPECT_NEAR(gradient, 79.6, 1.0);  // the figure the docs quote
  const auto& lumbar = find_restraint(m, "lumbar")->axis;
  EXPECT_GT(lumbar[0].stiffness, gradient);
  EXPECT_GT(lumbar[1].stiffness, gradient);
  EXPECT_LT((120.0 - 25.0) / (90 * kRadPerDeg), gradient);  // Dolan's passive secant would not hold it
}

// The lumbar flexion default against the seated, pelvis-restrained trunk of van Drunen et al. (2015),
// Exp Brain Res, doi:10.1007/s00221-014-4151-2: "the low-back natural frequency (~1 Hz)", rotation
// about L4/L5, muscle tone and reflexes included. Linearized about the seated posture with the
// pelvis held: I theta'' = -(k - K_g) theta, I the upper body's moment of inertia about the lumbar
// flexion axis and K_g its gravity (inverted-pendulum) stiffness -sum m n . ((n x r) x g), both
// from the model's masses and posture alone (docs/joint-restraints.md quotes I and K_g).
TEST(JointRestraint, BuiltinLumbarGivesTheSeatedTrunksNaturalFrequency) {
  const auto sc = builtin_occupant();
  const model::Model& m = sc.model;
  const model::State s = model::initial_state(m);
  model::Data d(m);
  test::kinematics_at(m, s, d);
  const int torso = m.find_segment("upper_torso");
  const Vec3 p_lumbar = d.seg[static_cast<std::size_t>(torso)].p_IO;
  const Vec3 n = d.seg[static_cast<std::size_t>(m.segments[torso].parent)].R_IK.col(1);  // pelvis y
  double inertia = 0.0, gravity_stiffness = 0.0;
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    if (!carried_by(m, k, torso)) continue;
    const auto& sd = d.seg[k];
    const Vec3 r = sd.p_IG - p_lumbar;
    const double mass = m.segments[k].mass;
    inertia += n.dot(sd.R_IK * m.segments[k].inertia_G * sd.R_IK.transpose() * n) + mass * n.cross(r).squaredNorm();
    gravity_stiffness -= mass * n.dot(n.cross(r).cross(m.gravity_I));
  }
  EXPECT_NEAR(inertia, 3.43, 0.01);  // the figures the docs quote
  EXPECT_NEAR(-gravity_stiffness, 83.5, 0.1);
  const auto& flexion = find_restraint(m, "lumbar")->axis[0];
  const double omega = std::sqrt((flexion.stiffness + gravity_stiffness) / inertia);
  EXPECT_NEAR(omega / (2.0 * kPi), 1.0, 0.01);  // ~1 Hz
  EXPECT_NEAR(flexion.damping / (2.0 * inertia * omega), 0.32, 0.01);  // fraction of critical damping
}

// The elbow's postural stiffness (Gomi & Osu 1998) holds the forearm and hand: their largest gravity
// moment deflects it by less than 30 deg (the estimate rule's allowance), where the relaxed passive
// stiffness (Wiegner & Watts 1986, at most 1.8 N m/rad) would let it fall by more than 90 deg.
TEST(JointRestraint, BuiltinElbowHoldsTheForearmAgainstGravity) {
  const auto sc = builtin_occupant();
  for (const char* side : {"left", "right"}) {
    const double moment = gravity_gradient(sc.model, std::string("forearm_") + side);
    EXPECT_NEAR(moment, 3.32, 0.02) << side;  // the figure the docs quote
    const double k = find_restraint(sc.model, std::string("elbow_") + side)->axis[0].stiffness;
    EXPECT_LT(moment / k, 30.0 * kRadPerDeg) << side;
    EXPECT_GT(moment / 1.8, 90.0 * kRadPerDeg) << side;
  }
}

TEST(JointRestraint, ScenarioModifiesDefaultsJointByJoint) {
  const auto sc = load(R"(
duration: 0.1
occupant: {builtin: ucin-50th-male}
joint_restraints:
  - joint: head_neck
    damping: 2.0
    flexion: {stiffness: 40, neutral_deg: 5}
  - joint: knee_left
    replace: true
    twist: {friction: {torque: 0.5, slip_rate: 0.2}}
)");
  const model::Model& m = sc.model;
  ASSERT_EQ(m.joint_restraints.size(), 11u);
  const auto* head = find_restraint(m, "head_neck");
  EXPECT_DOUBLE_EQ(head->axis[0].stiffness, 40.0);
  EXPECT_NEAR(head->axis[0].neutral, 5 * kRadPerDeg, 1e-12);
  EXPECT_DOUBLE_EQ(head->axis[1].stiffness, 25.0);                 // kept
  EXPECT_NEAR(head->axis[0].limit_hi, 25 * kRadPerDeg, 1e-12);            // kept
  for (const auto& ax : head->axis) EXPECT_DOUBLE_EQ(ax.damping, 2.0);  // shorthand: every axis
  const auto* knee = find_restraint(m, "knee_left");
  EXPECT_DOUBLE_EQ(knee->axis[0].stiffness, 0.0);  // replaced: nothing else
  EXPECT_FALSE(knee->axis[0].has_limits());
  EXPECT_DOUBLE_EQ(knee->axis[2].friction.mu, 0.5);
  EXPECT_DOUBLE_EQ(knee->axis[2].friction.v_slip, 0.2);
}

TEST(JointRestraint, DefaultsCanBeDroppedAndJointsNamedBySegment) {
  const auto sc = load(R"(
duration: 0.1
occupant: {builtin: ucin-50th-male, joint_restraints: none}
joint_restraints:
  - {joint: neck, name: c7, lateral: {table_deg: [[10, 1], [20, 3]]}}
)");
  const model::Model& m = sc.model;
  ASSERT_EQ(m.joint_restraints.size(), 1u);
  const auto& e = m.joint_restraints[0];
  EXPECT_EQ(e.segment, m.find_segment("neck"));  // the segment's joint: lower_neck
  EXPECT_EQ(e.name, "c7");
  EXPECT_EQ(m.element_channels[0].name, "joint_restraint.c7.flexion.angle");
  // a one-sided table starting at 10 deg gets (0, 0) in front, angles in rad
  ASSERT_EQ(e.axis[1].table.x.size(), 3u);
  EXPECT_DOUBLE_EQ(e.axis[1].table.x[0], 0.0);
  EXPECT_NEAR(e.axis[1].table.x[2], 20 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(forces::axis_torque(e.axis[1], -15 * kRadPerDeg, 0.0), 2.0, 1e-12);  // odd: resists -15 deg with +2 N m
}

TEST(JointRestraint, CoordinatesOfBryantRevoluteAndUniversalJoints) {
  const auto sc = load(R"(
duration: 0.1
segments:
  - {name: a, parent: vehicle, joint: {type: bryant}, mass: 1, inertia: [0.01, 0.01, 0.01],
     initial: {angles_deg: [10, 20, 30]}}
  - {name: b, parent: a, joint: {type: revolute, axis: [0, 1, 0], name: hinge}, mass: 1,
     inertia: [0.01, 0.01, 0.01]}
  - {name: c, parent: a, joint: {type: universal}, mass: 1, inertia: [0.01, 0.01, 0.01]}
  - {name: d, parent: a, joint: {type: revolute, axis: [1, 0, 0]}, mass: 1, inertia: [0.01, 0.01, 0.01]}
joint_restraints:
  - {joint: a, angles: coordinates, neutral_deg: initial, beta: {stiffness: 3}}
  - {joint: hinge, angles: coordinates, angle: {limits_deg: [-10, 120], stop_stiffness: 50}}
  - {joint: c, angles: coordinates, damping: 0.1, angle2: {stiffness: 2}}
  - {joint: d, name: hinge_swing, lateral: {stiffness: 1}}
)");
  const model::Model& m = sc.model;
  ASSERT_EQ(m.joint_restraints.size(), 4u);
  EXPECT_EQ(m.joint_restraints[0].n_axes, 3);
  EXPECT_NEAR(m.joint_restraints[0].axis[2].neutral, 30 * kRadPerDeg, 1e-12);
  EXPECT_EQ(m.joint_restraints[1].n_axes, 1);
  EXPECT_EQ(m.joint_restraints[2].n_axes, 2);
  EXPECT_DOUBLE_EQ(m.joint_restraints[2].axis[1].damping, 0.1);
  const std::vector<std::string> first = {"joint_restraint.a_joint.alpha.angle", "joint_restraint.hinge.angle.angle",
                                          "joint_restraint.c_joint.angle1.angle",
                                          "joint_restraint.hinge_swing.flexion.angle"};
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(m.element_channels[static_cast<std::size_t>(m.joint_restraints[i].channel_offset)].name, first[i]);
}

// `angles: cardan` on a ball joint: three axes named as for swing-twist, `neutral_deg: initial` at the
// Cardan angles of the initial posture (the ball joint posed by Bryant angles [-10, 30, 20] deg),
// and no swing stop.
TEST(JointRestraint, CardanAnglesFromYaml) {
  const std::string head = R"(
duration: 0.1
segments:
  - {name: thigh, parent: vehicle, joint: {type: ball, name: hip}, mass: 1, inertia: [0.01, 0.01, 0.01],
     initial: {angles_deg: [-10, 30, 20]}}
joint_restraints:
)";
  const auto sc = load(head + "  - {joint: hip, angles: cardan, neutral_deg: initial, lateral: {stiffness: 5}}\n");
  const auto& e = sc.model.joint_restraints.at(0);
  EXPECT_EQ(e.angles, model::RestraintAngles::Cardan);
  ASSERT_EQ(e.n_axes, 3);
  const Mat3 R0 = dynamics::joint_rotation(sc.model.segments[0], sc.model.segments[0].q0.data());
  const Vec3 initial = forces::cardan_yxz(R0).angle;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(e.axis[static_cast<std::size_t>(i)].neutral, initial(i), 1e-12) << i;
  EXPECT_EQ(sc.model.element_channels[static_cast<std::size_t>(e.channel_offset)].name, "joint_restraint.hip.flexion.angle");
  const auto ds = errors_of(head + "  - {joint: hip, angles: cardan, swing_stop: {limit_deg: 90, stiffness: 5}}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].path, "joint_restraints[0].swing_stop");
}

TEST(JointRestraint, InputMistakesAreReported) {
  const std::string body = R"(
duration: 0.1
segments:
  - {name: arm, parent: vehicle, joint: {type: ball, name: shoulder}, mass: 1, inertia: [0.01, 0.01, 0.01]}
  - {name: box, parent: arm, joint: {type: fixed}, mass: 1, inertia: [0.01, 0.01, 0.01]}
)";
  const auto expect_error = [&](const std::string& section, const std::string& path, const std::string& text) {
    const auto ds = errors_of(body + section);
    const bool found = std::any_of(ds.begin(), ds.end(), [&](const scenario::Diagnostic& d) {
      return d.path == path && d.message.find(text) != std::string::npos;
    });
    std::string all;
    for (const auto& d : ds) all += d.str() + "\n";
    EXPECT_TRUE(found) << section << "\nexpected " << path << ": " << text << "\ngot:\n" << all;
  };
  expect_error("joint_restraints: [{joint: box}]", "joint_restraints[0].joint", "is fixed");
  expect_error("joint_restraints: [{joint: shoulder, flexion: {table_deg: [[-10, -1], [-5, 0]]}}]",
               "joint_restraints[0].flexion.table_deg", "must span angle 0");
  expect_error("joint_restraints: [{joint: shoulder, flexion: {table_deg: [[-10, -1], [10, 3]]}}]",
               "joint_restraints[0].flexion.table_deg", "must pass through (0, 0)");
  expect_error("joint_restraints: [{joint: shoulder, flexion: {stiffness: 1, table_deg: [[0, 0], [1, 1]]}}]",
               "joint_restraints[0].flexion.table_deg", "not both");
  expect_error("joint_restraints: [{joint: shoulder, twist: {friction: {torque: 1, slip_rate: 0}}}]",
               "joint_restraints[0].twist.friction.slip_rate", "positive");
  expect_error("joint_restraints: [{joint: shoulder, neutral_deg: [1, 2]}]", "joint_restraints[0].neutral_deg",
               "3");
  expect_error("joint_restraints: [{joint: shoulder, replace: maybe}]", "joint_restraints[0].replace",
               "true or false");
  expect_error("joint_restraints: [{joint: shoulder, name: x}, {joint: box}]", "joint_restraints[1].joint", "fixed");
  expect_error("joint_restraints: [{joint: shoulder, swing_stop: {limit_deg: 120}}]", "joint_restraints[0].swing_stop",
               "needs a stop law");
  expect_error("joint_restraints: [{joint: shoulder, swing_stop: {limit_deg: 180, stiffness: 5}}]",
               "joint_restraints[0].swing_stop.limit_deg", "below 180 deg");
  expect_error("joint_restraints: [{joint: shoulder, swing_stop: {limit_deg: 90, cubic: -1}}]",
               "joint_restraints[0].swing_stop.cubic", "non-negative");
  expect_error("joint_restraints: [{joint: shoulder, swing_stop: 90}]", "joint_restraints[0].swing_stop", "map");
  // a misspelt key is the one error (not also "needs a stop law")
  EXPECT_EQ(errors_of(body + "joint_restraints: [{joint: shoulder, swing_stop: {limit_deg: 90, stiffnes: 5}}]").size(), 1u);
}

// `swing_stop` on a swing-twist restraint, in degrees; `none` drops the built-in shoulders' cone.
TEST(JointRestraint, SwingStopIsReadAndCanBeDropped) {
  const auto sc = load(R"(
duration: 0.1
occupant: {builtin: ucin-50th-male}
joint_restraints:
  - {joint: shoulder_left, swing_stop: none}
  - {joint: lumbar, swing_stop: {limit_deg: 100, cubic: 7000}}
)");
  const model::Model& m = sc.model;
  EXPECT_FALSE(find_restraint(m, "shoulder_left")->swing_stop.active());
  const auto& right = find_restraint(m, "shoulder_right")->swing_stop;  // the built-in, kept
  EXPECT_NEAR(right.limit, 150 * kRadPerDeg, 1e-12);
  const auto& lumbar = find_restraint(m, "lumbar")->swing_stop;
  EXPECT_NEAR(lumbar.limit, 100 * kRadPerDeg, 1e-12);
  EXPECT_EQ(lumbar.stiffness, 0.0);
  EXPECT_EQ(lumbar.cubic, 7000.0);
}

}  // namespace
}  // namespace occusim
