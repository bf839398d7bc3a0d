// Settling (issue 3, item 6): a damped pre-run brings the model to static equilibrium, and the
// real run then starts at rest: nothing moves while the vehicle keeps a constant velocity.
#include <gtest/gtest.h>

#include <cmath>

#include "occusim/forces/belt.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/settle.hpp"

namespace occusim {
namespace {

model::Model pendulum_at(double theta0) {
  model::Model m;
  model::Segment s;
  s.name = "bob";
  s.joint = model::JointType::Revolute;
  s.axis1 = Vec3::UnitY();
  s.r = Vec3(0, 0, 0.5);
  s.mass = 2.0;
  s.inertia_G = Vec3(0.02, 0.02, 0.01).asDiagonal();
  s.q0 = VecX::Constant(1, theta0);
  m.segments.push_back(s);
  m.vehicle.v0 = Vec3(13.4, 0, 0);                            // moving at constant speed
  m.vehicle.linear[0] = {{0.2, 0.25, 0.3}, {0.0, -50.0, 0.0}};  // a pulse that settling ignores
  return model::build(m);
}

TEST(Settle, ReachesEquilibriumAndTheRunStartsAtRest) {
  const model::Model m = pendulum_at(1.0);  // 57 deg from hanging
  sim::Options o;
  o.duration = 0.15;
  o.output_rate = 1000.0;
  const sim::SettleResult st = sim::settle(m, o, {5.0, 8.0});  // near critical damping 2 sqrt(mgl/I_O) = 8.6 1/s
  ASSERT_TRUE(st.run.completed()) << st.run.message;
  EXPECT_NEAR(st.state.q[0], 0.0, 1e-6);     // hangs straight down: the equilibrium
  EXPECT_LT(st.residual_speed, 1e-5);
  EXPECT_EQ(st.state.u[0], 0.0);              // the scenario's initial speed
  EXPECT_GT(st.pelvis_shift, 0.1);            // it really moved there
  double max_speed = 0.0;
  const auto r = sim::run(m, st.state, o, [&](const model::State& s, const model::Data&) {
    max_speed = std::max(max_speed, std::abs(s.u[0]));
  });
  ASSERT_TRUE(r.completed());
  EXPECT_LT(max_speed, 1e-5);  // before the pulse (t < 0.2 s) nothing moves
}

TEST(Settle, NoSettlingKeepsTheGivenPosture) {
  const model::Model m = pendulum_at(0.3);
  const sim::SettleResult st = sim::settle(m, sim::Options{}, {0.0, 20.0});
  EXPECT_EQ(st.state.q[0], 0.3);
}

// A belt fitted on the settled occupant that its pretensioner would retract completely: settle
// reports it at the pretensioner's key, with the belt fitted to the settled length, which is the
// analytic rest position's: 0.4 m of
// strap at t = 0, less the 5 mm drop and the floor's static deflection m g / k
// (tests/data/scenarios/pretensioner_too_long_after_settling.yaml).
TEST(Settle, PretensionerLongerThanTheSettledBeltIsReportedWithItsLength) {
  const auto sc = scenario::load_file(std::string(OCCUSIM_SOURCE_DIR) +
                                      "/tests/data/scenarios/pretensioner_too_long_after_settling.yaml");
  const scenario::Diagnostic at = scenario::site(sc, "belts[0].pretensioner.length");
  EXPECT_EQ(at.line, 30);
  EXPECT_EQ(at.path, "belts[0].pretensioner.length");
  const sim::SettleResult st = sim::settle(sc.model, sc.run, sc.settle);
  ASSERT_EQ(st.fit_problems.size(), 1u) << "settle fitted a belt shorter than its pretensioner";
  EXPECT_EQ(st.fit_problems[0].key, "belts[0].pretensioner.length");
  EXPECT_EQ(st.fit_problems[0].element, 0);
  EXPECT_NEAR(st.model.belts[0].reference_length, 0.4 - 0.005 - 30 * 9.81 / 1e5, 1e-6);
  EXPECT_EQ(st.model.belts[0].pretensioner.length, 0.398);
  EXPECT_EQ(st.phases, 1);  // stopped there: no second phase against a belt that cannot be fitted
}

}  // namespace
}  // namespace occusim
