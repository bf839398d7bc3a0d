// Data's buffers scale with the model (issue 18, item 10): the articulated-body path, the default,
// needs no dense nv x nv matrix, so Data allocates Kane's (a_pq, its factor, the dense LLT and the
// partial velocities over each segment's chain) only when Kane's equations are first evaluated.
#include <gtest/gtest.h>

#include <random>

#include "../support/random_tree.hpp"
#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/model/data.hpp"

namespace occusim {
namespace {

// fails before issue 18 (commit 63ae30c): Data(m) allocated three dense nv x nv matrices (about
// 3 x 3 GB for this model) whatever the formulation.
TEST(Data, TenThousandSegmentsOnTheArticulatedBodyPathAllocateNoDenseMatrix) {
  std::mt19937 rng(18);
  const model::Model m = test::random_tree(rng, 10000);
  ASSERT_GT(m.nv, 10000);
  model::Data d(m);
  const model::State s = test::random_state(rng, m);
  ASSERT_TRUE(dynamics::forward_dynamics(m, s, d, dynamics::Formulation::ArticulatedBody));
  EXPECT_TRUE(d.udot.allFinite());
  EXPECT_EQ(d.mass_matrix.size(), 0);
  EXPECT_EQ(d.factor.size(), 0);
  EXPECT_FALSE(d.llt.has_value());
  std::size_t partial_columns = 0;
  for (const auto& sd : d.seg)
    partial_columns += static_cast<std::size_t>(sd.w_partial.cols() + sd.v_partial.cols() + sd.w_partial_dot.cols() +
                                                sd.v_partial_dot.cols() + sd.IW.cols() + sd.u_support.size());
  EXPECT_EQ(partial_columns, 0u);
}

// The Kane path sizes its buffers on first use, and gives the articulated-body accelerations.
TEST(Data, KaneBuffersAreSizedOnFirstUse) {
  std::mt19937 rng(81);
  const model::Model m = test::random_tree(rng, 9);
  const model::State s = test::random_state(rng, m);
  model::Data aba(m), kane(m);
  ASSERT_TRUE(dynamics::forward_dynamics(m, s, aba, dynamics::Formulation::ArticulatedBody));
  ASSERT_TRUE(dynamics::forward_dynamics(m, s, kane, dynamics::Formulation::Kane));
  EXPECT_EQ(kane.mass_matrix.rows(), m.nv);
  EXPECT_EQ(kane.factor.cols(), m.nv);
  EXPECT_LT((kane.udot - aba.udot).norm(), 1e-10 * (1.0 + aba.udot.norm()));
}

}  // namespace
}  // namespace occusim
