// Which channels feed the injury criteria (output/injury_channels.hpp): the built-in occupant's
// names by default, the scenario's `injury:` section when given, nothing for a model without them.
#include <gtest/gtest.h>

#include "occusim/output/injury_channels.hpp"
#include "occusim/scenario/scenario.hpp"

namespace occusim::output {
namespace {

TEST(InjuryChannels, DefaultsAreTheBuiltInOccupantsNames) {
  const auto sc = scenario::load_string("duration: 0.1\noccupant: {builtin: ucin-50th-male}\n", "d.yaml");
  const injury::ChannelMap m = injury_channel_map(sc.model, sc.injury);
  EXPECT_EQ(m.head_acc[0], "head.cg.acc.inertial.x");
  EXPECT_EQ(m.head_angvel[2], "head.angvel.local.z");
  EXPECT_EQ(m.chest_acc[1], "upper_torso.cg.acc.inertial.y");
  EXPECT_EQ(m.neck_fz, "head_neck.load.force.z");
  EXPECT_EQ(m.neck_my, "head_neck.load.moment.y");
  EXPECT_EQ(m.femur_left, "hip_left.load.force.z");
  EXPECT_EQ(m.femur_right, "hip_right.load.force.z");
  EXPECT_DOUBLE_EQ(m.oc_offset, 0.0);
  // Every name exists among the run's channels.
  EXPECT_NO_THROW(InjuryRecorder(sim::channel_list(sc.model, sc.channels), m));
}

TEST(InjuryChannels, TheScenarioSectionOverridesThem) {
  const auto sc = scenario::load_string(
      "duration: 0.1\noccupant: {builtin: ucin-50th-male}\n"
      "injury: {head: neck, chest: pelvis, upper_neck: lower_neck, femur_left: knee_left, neck_moment_offset: 0.02}\n",
      "o.yaml");
  const injury::ChannelMap m = injury_channel_map(sc.model, sc.injury);
  EXPECT_EQ(m.head_acc[0], "neck.cg.acc.inertial.x");
  EXPECT_EQ(m.chest_acc[0], "pelvis.cg.acc.inertial.x");
  EXPECT_EQ(m.neck_fx, "lower_neck.load.force.x");
  EXPECT_EQ(m.femur_left, "knee_left.load.force.z");
  EXPECT_EQ(m.femur_right, "hip_right.load.force.z");
  EXPECT_DOUBLE_EQ(m.oc_offset, 0.02);
}

TEST(InjuryChannels, AModelWithoutThoseSegmentsHasNoCriteria) {
  const auto sc = scenario::load_string(
      "duration: 0.1\nsegments:\n  - {name: box, parent: vehicle, joint: {type: free}, mass: 1, inertia: [1, 1, 1]}\n",
      "b.yaml");
  const injury::ChannelMap m = injury_channel_map(sc.model, sc.injury);
  EXPECT_TRUE(m.head_acc[0].empty());
  EXPECT_TRUE(m.chest_acc[0].empty());
  EXPECT_TRUE(m.neck_fz.empty());
  EXPECT_TRUE(m.femur_left.empty());
}

}  // namespace
}  // namespace occusim::output
