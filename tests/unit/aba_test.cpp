// The articulated-body fast path against Kane's equations (the reference) on random trees with
// every joint type, random loads and a translating, rotating vehicle (docs/architecture.md decision 2).
#include <gtest/gtest.h>

#include <random>

#include "../support/alloc_counter.hpp"
#include "../support/random_tree.hpp"
#include "../support/small_models.hpp"
#include "occusim/dynamics/aba.hpp"
#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/dynamics/kane.hpp"
#include "occusim/dynamics/kinematics.hpp"

namespace occusim {
namespace {

TEST(ArticulatedBody, MatchesKaneOnRandomTrees) {
  for (int seed = 0; seed < 40; ++seed) {
    std::mt19937 rng(900 + seed);
    model::Model spec = test::random_tree(rng, 1 + seed % 15, seed % 2 ? model::JointType::Free : model::JointType::Ball);
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    for (int i = 0; i < 3; ++i) {
      spec.vehicle.linear[i] = {{0.0, 1.0}, {u(rng), u(rng)}};
      spec.vehicle.angular[i] = {{0.0, 1.0}, {0.2 * u(rng), 0.2 * u(rng)}};
    }
    const model::Model m = model::build(spec);
    model::Data d(m);
    model::State s = test::random_state(rng, m);
    s.t = 0.4;
    s.vehicle.p_IV = test::random_vec(rng, -3, 3);
    s.vehicle.q_IV = Quat::UnitRandom();
    s.vehicle.v_IV = test::random_vec(rng, -10, 10);
    s.vehicle.w_V = test::random_vec(rng, -2, 2);
    test::kinematics_at(m, s, d);
    dynamics::clear_loads(d);
    for (auto& sd : d.seg) {
      sd.F = test::random_vec(rng, -100, 100);
      sd.M = test::random_vec(rng, -10, 10);
    }
    dynamics::partial_velocities(m, s, d);
    dynamics::kane_equations(m, d);
    ASSERT_TRUE(dynamics::solve_accelerations(m, d));
    const VecX kane = d.udot;
    d.udot.setZero();
    ASSERT_TRUE(dynamics::articulated_body(m, s, d));
    EXPECT_LT((d.udot - kane).norm(), 1e-10 * (1.0 + kane.norm())) << "seed " << seed << " nv " << m.nv;
  }
}

TEST(ArticulatedBody, ForwardDynamicsAllocatesNothing) {
  OCCUSIM_REQUIRE_ALLOCATION_COUNTER();
  std::mt19937 rng(17);
  const model::Model m = test::random_tree(rng, 12);
  model::Data d(m);
  const model::State s = test::random_state(rng, m);
  dynamics::forward_dynamics(m, s, d, dynamics::Formulation::ArticulatedBody);
  test::AllocationScope scope;
  for (int i = 0; i < 10; ++i) dynamics::forward_dynamics(m, s, d, dynamics::Formulation::ArticulatedBody);
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace occusim
