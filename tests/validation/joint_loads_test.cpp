// Joint loads (dynamics/joint_loads.hpp) as the output channels report them: a hanging, static chain
// carries at each joint the weight below it (and the moment of an offset mass); in a belted sled
// run, every segment obeys Newton's second law and Euler's equation with the channel loads of its
// joints, the segment's inertia from the solved accelerations, and the applied loads recomputed
// here without the joint restraints (whose couples must therefore be part of the channel loads).
#include "occusim/dynamics/joint_loads.hpp"

#include <gtest/gtest.h>
#include "../support/small_models.hpp"

#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/dynamics/kinematics.hpp"
#include "occusim/forces/belt.hpp"
#include "occusim/forces/contact.hpp"
#include "occusim/forces/gravity.hpp"
#include "occusim/forces/seat.hpp"
#include "occusim/sim/channels.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"

namespace occusim {
namespace {

// Force and moment channels of one joint from a sampled row, in the channel's (child) axes.
struct Cell {
  Vec3 f, n;
};
Cell cell(const std::vector<sim::Channel>& ch, const std::vector<double>& row, const std::string& joint) {
  Cell c;
  for (std::size_t i = 0; i < ch.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      const std::string ax = std::string(1, "xyz"[a]);
      if (ch[i].name == joint + ".load.force." + ax) c.f[a] = row[i];
      if (ch[i].name == joint + ".load.moment." + ax) c.n[a] = row[i];
    }
  return c;
}

const char* kChain = R"(
duration: 0.1
segments:
  - name: s1
    parent: vehicle
    joint: {type: fixed, name: j1, parent_point: [0, 0, 0], child_point: [0, 0, -0.2]}
    mass: 2.0
    inertia: [0.01, 0.01, 0.01]
  - name: s2
    parent: s1
    joint: {type: revolute, name: j2, parent_point: [0, 0, 0.2], child_point: [0, 0, -0.15]}
    mass: 3.0
    inertia: [0.02, 0.02, 0.01]
  - name: s3
    parent: s2
    joint: {type: ball, name: j3, parent_point: [0, 0, 0.15], child_point: [0, 0, -0.1]}
    mass: 1.5
    inertia: [0.01, 0.01, 0.005]
  - name: arm
    parent: s1
    joint: {type: fixed, name: j4, parent_point: [0.1, 0, 0], child_point: [-0.1, 0, 0]}
    mass: 0.5
    inertia: [0.001, 0.001, 0.001]
)";

TEST(JointLoads, HangingStaticChainCarriesTheWeightBelow) {
  const scenario::Scenario sc = scenario::load_string(kChain, "chain.yaml");
  const model::Model& m = sc.model;
  const model::State s = model::initial_state(m);
  model::Data d(m);
  ASSERT_TRUE(dynamics::forward_dynamics(m, s, d, dynamics::Formulation::ArticulatedBody));
  EXPECT_LT(d.udot.cwiseAbs().maxCoeff(), 1e-10);  // hanging straight: at rest stays at rest
  dynamics::joint_loads(m, s, d);
  const auto ch = sim::channel_list(m, {});
  std::vector<double> row(ch.size());
  sim::sample(m, {}, s, d, row);
  const double g = m.gravity_I.z();
  // Children hang below their joints: J211 reports the load of the lower part on the upper one,
  // so the weight below pulls with Fz > 0 (tension); the arm's weight 0.2 m ahead of j1 bends it.
  const struct {
    const char* joint;
    double below, my;
  } expect[] = {{"j1", 7.0, -0.2 * 0.5 * g}, {"j2", 4.5, 0.0}, {"j3", 1.5, 0.0}, {"j4", 0.5, -0.1 * 0.5 * g}};
  for (const auto& e : expect) {
    const Cell c = cell(ch, row, e.joint);
    EXPECT_NEAR(c.f.z(), e.below * g, 1e-9) << e.joint;
    EXPECT_NEAR(c.f.x(), 0.0, 1e-9) << e.joint;
    EXPECT_NEAR(c.f.y(), 0.0, 1e-9) << e.joint;
    EXPECT_NEAR(c.n.y(), e.my, 1e-9) << e.joint;
    EXPECT_NEAR(c.n.x(), 0.0, 1e-9) << e.joint;
    EXPECT_NEAR(c.n.z(), 0.0, 1e-9) << e.joint;
  }
}

// An upright column (each child's mass centre above its joint, like torso, neck and head) with a
// "head" whose mass centre is 5 cm anterior of its joint: J211 calls the load of the lower part on
// the upper one compression (Fz < 0), and the head's weight, which would rotate it chin-down, is
// resisted by a flexion moment (My > 0) -- the signs of an upright Hybrid III neck.
const char* kColumn = R"(
duration: 0.1
segments:
  - name: base
    parent: vehicle
    joint: {type: fixed, name: j1, parent_point: [0, 0, 0], child_point: [0, 0, 0.2]}
    mass: 2.0
    inertia: [0.01, 0.01, 0.01]
  - name: top
    parent: base
    joint: {type: fixed, name: j2, parent_point: [0, 0, -0.2], child_point: [-0.05, 0, 0.1]}
    mass: 4.0
    inertia: [0.02, 0.02, 0.01]
)";

TEST(JointLoads, UprightColumnIsInCompressionAndAForwardHeadInFlexion) {
  const scenario::Scenario sc = scenario::load_string(kColumn, "column.yaml");
  const model::Model& m = sc.model;
  const model::State s = model::initial_state(m);
  model::Data d(m);
  ASSERT_TRUE(dynamics::forward_dynamics(m, s, d, dynamics::Formulation::ArticulatedBody));
  dynamics::joint_loads(m, s, d);
  const auto ch = sim::channel_list(m, {});
  std::vector<double> row(ch.size());
  sim::sample(m, {}, s, d, row);
  const double g = m.gravity_I.z();
  const Cell top = cell(ch, row, "j2"), base = cell(ch, row, "j1");
  EXPECT_NEAR(top.f.z(), -4.0 * g, 1e-9);        // compression
  EXPECT_NEAR(top.n.y(), 0.05 * 4.0 * g, 1e-9);  // flexion
  EXPECT_NEAR(base.f.z(), -6.0 * g, 1e-9);
  EXPECT_NEAR(base.n.y(), 0.05 * 4.0 * g, 1e-9);  // the top's weight acts 5 cm ahead of j1 too
}

// Applied loads on each segment without the joint restraints: gravity, seat, belts, planes, contacts.
void external_loads(const model::Model& m, const model::State& s, model::Data& e) {
  test::kinematics_at(m, s, e);
  dynamics::clear_loads(e);
  forces::apply_gravity(m, e);
  forces::apply_seat(m, s, e);
  forces::apply_belts(m, s, e);
  forces::apply_contacts(m, s, e);
}

// The load of the parent on segment k at O_k, inertial axes, from the channels.
struct Load {
  Vec3 f = Vec3::Zero(), n = Vec3::Zero();
};
Load from_channels(const model::Model& m, const model::Data& d, const std::vector<sim::Channel>& ch,
                   const std::vector<double>& row, std::size_t k) {
  const model::Segment& seg = m.segments[k];
  if (seg.joint == model::JointType::Free) return {};
  const Cell c = cell(ch, row, seg.joint_name);
  const double sign = seg.r.z() < 0.0 ? 1.0 : -1.0;  // J211: load of the lower part on the upper
  return {sign * (d.seg[k].R_IK * c.f), sign * (d.seg[k].R_IK * c.n)};
}

TEST(JointLoads, EverySegmentObeysNewtonAndEulerInABeltedSledRun) {
  scenario::Scenario sc = scenario::load_file(std::string(OCCUSIM_SOURCE_DIR) + "/scenarios/default.yaml");
  const model::Model& m = sc.model;
  ASSERT_FALSE(m.joint_restraints.empty());
  sim::Options o = sc.run;
  o.duration = 0.12;
  o.output_rate = 500.0;
  const auto ch = sim::channel_list(m, {});
  std::vector<double> row(ch.size());
  model::Data e(m);
  double worst_f = 0, worst_n = 0, scale_f = 0, restraint_n = 0;
  const auto r = sim::run(m, o, [&](const model::State& s, const model::Data& d) {
    sim::sample(m, {}, s, d, row);
    external_loads(m, s, e);
    for (std::size_t k = 0; k < m.segments.size(); ++k) {
      const model::Segment& seg = m.segments[k];
      const auto& sd = d.seg[k];
      const Load in = from_channels(m, d, ch, row, k);
      Vec3 F = e.seg[k].F + in.f, M = e.seg[k].M + in.n + (sd.p_IO - sd.p_IG).cross(in.f);
      for (std::size_t c = k + 1; c < m.segments.size(); ++c) {
        if (m.segments[c].parent != static_cast<int>(k)) continue;
        const Load out = from_channels(m, d, ch, row, c);  // the child pushes back
        F -= out.f;
        M -= out.n + (d.seg[c].p_IO - sd.p_IG).cross(out.f);
      }
      const Mat3 I = sd.R_IK * seg.inertia_G * sd.R_IK.transpose();
      worst_f = std::max(worst_f, (F - seg.mass * sd.a_IG).norm());
      worst_n = std::max(worst_n, (M - I * sd.alpha_IK - sd.w_IK.cross(I * sd.w_IK)).norm());
      scale_f = std::max(scale_f, in.f.norm());
      restraint_n = std::max(restraint_n, (d.seg[k].M - e.seg[k].M).norm());
    }
  });
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_GT(scale_f, 100.0);    // the joints do carry loads
  EXPECT_GT(restraint_n, 1.0);  // and the restraints do act: leaving them out would fail below
  EXPECT_LT(worst_f, 1e-8 * scale_f);
  EXPECT_LT(worst_n, 1e-8 * scale_f);
}

}  // namespace
}  // namespace occusim
