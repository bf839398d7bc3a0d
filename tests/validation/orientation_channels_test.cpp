// The orientation and laboratory channels (sim/channels.cpp): `SEGMENT.angle.veh.*` (Bryant
// angles of R_VK), `SEGMENT.angle.inertial.*` (of R_IK) and, for output.lab_channels, the NBDL
// laboratory convention (x forward, z up, flexion positive), on a vehicle pitching at a known rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "occusim/sim/channels.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"

namespace occusim {
namespace {

// The vehicle pitches (positive about y) at 300 deg/s (angle history given in degrees: a straight
// line, reproduced exactly); a bryant-jointed box starts at known angles relative to it, and a
// revolute-jointed "head" is pitched 25 deg (positive: its z axis tips forward, i.e. extension).
const char* kYaml = R"(
duration: 0.1
gravity: [0, 0, 0]
output: {rate: 1000, lab_channels: [head]}
vehicle:
  pulse:
    ry: {unit: deg, points: [[0, 0], [0.05, 15], [0.1, 30]]}
segments:
  - name: box
    parent: vehicle
    joint: {type: bryant, parent_point: [0, 0, 0]}
    mass: 1
    inertia: [0.01, 0.02, 0.03]
    initial: {angles_deg: [10, 20, 30]}
  - name: head
    parent: vehicle
    joint: {type: revolute, axis: [0, 1, 0], parent_point: [0, 0, 0.1], child_point: [0, 0, 0]}
    mass: 1
    inertia: [0.01, 0.01, 0.01]
    initial: {angle_deg: 25}
)";

std::map<std::string, double> row_at(double t) {
  const scenario::Scenario sc = scenario::load_string(kYaml, "orientation.yaml");
  const auto channels = sim::channel_list(sc.model, sc.channels);
  std::vector<double> row(channels.size());
  std::map<std::string, double> out;
  sim::run(sc.model, sc.run, [&](const model::State& s, const model::Data& d) {
    if (std::abs(s.t - t) > 1e-9) return;
    sim::sample(sc.model, sc.channels, s, d, row);
    for (std::size_t i = 0; i < channels.size(); ++i) out[channels[i].name] = row[i];
  });
  return out;
}

TEST(OrientationChannels, BryantAnglesRelativeToVehicleAndInertialFrame) {
  // At t = 0 the vehicle frame is the inertial frame: both sets of angles are the box's joint angles.
  const auto r0 = row_at(0.0);
  ASSERT_FALSE(r0.empty());
  for (const char* frame : {"veh", "inertial"}) {
    EXPECT_NEAR(r0.at(std::string("box.angle.") + frame + ".alpha"), 10.0, 1e-9) << frame;
    EXPECT_NEAR(r0.at(std::string("box.angle.") + frame + ".beta"), 20.0, 1e-9) << frame;
    EXPECT_NEAR(r0.at(std::string("box.angle.") + frame + ".gamma"), 30.0, 1e-9) << frame;
  }
  // At 50 ms the vehicle has pitched 15 deg (its angle history is a straight line: it starts with
  // that rate). The head started with the vehicle's angular velocity (zero joint speed), spins
  // torque-free about its principal y axis (joint at its mass centre, no gravity), so it keeps
  // pitching with the vehicle: 25 deg relative to it, 25 + 15 deg relative to the laboratory.
  const auto r = row_at(0.05);
  ASSERT_FALSE(r.empty());
  EXPECT_NEAR(r.at("vehicle.angle.beta"), 15.0, 1e-6);
  EXPECT_NEAR(r.at("head.angle.veh.beta"), 25.0, 1e-6);
  EXPECT_NEAR(r.at("head_joint.angle.beta"), 25.0, 1e-6);
  EXPECT_NEAR(r.at("head.angle.inertial.beta"), 40.0, 1e-6);
  EXPECT_NEAR(r.at("head.angle.inertial.alpha"), 0.0, 1e-9);
  // NBDL convention: flexion = -beta (the J211 y axis points right, the lab's left).
  EXPECT_NEAR(r.at("head.lab.flexion"), -40.0, 1e-6);
}

TEST(OrientationChannels, LabPositionAndAccelerationAreZUp) {
  const auto r = row_at(0.0);
  ASSERT_FALSE(r.empty());
  // The head's mass centre is 0.1 m BELOW the vehicle origin (J211 z down): lab z = -0.1.
  EXPECT_NEAR(r.at("head.cg.pos.inertial.z"), 0.1, 1e-12);
  EXPECT_NEAR(r.at("head.cg.lab.pos.z"), -0.1, 1e-12);
  EXPECT_NEAR(r.at("head.cg.lab.pos.x"), r.at("head.cg.pos.inertial.x"), 1e-15);
  EXPECT_NEAR(r.at("head.cg.lab.acc.x"), r.at("head.cg.acc.inertial.x"), 1e-15);
  EXPECT_NEAR(r.at("head.cg.lab.acc.z"), -r.at("head.cg.acc.inertial.z"), 1e-15);
  EXPECT_EQ(r.count("box.lab.flexion"), 0u);  // only the listed segments
}

}  // namespace
}  // namespace occusim
