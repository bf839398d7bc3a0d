// Issue 3: seated at rest under gravity, after settling, the seat's forces balance the occupant's
// weight within 1% and nothing moves (the 50th male with its default joint restraints on the
// ready-made seat of tests/data/scenarios/seated_50th.yaml, docs/seat.md).
#include <gtest/gtest.h>

#include "../support/small_models.hpp"
#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/dynamics/kinematics.hpp"
#include "occusim/forces/belt.hpp"
#include "occusim/setup/fit_elements.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/settle.hpp"

namespace occusim {
namespace {

// Columns of element channels whose name starts with `prefix` and holds ".force.veh." (x, y, z).
std::vector<int> force_columns_of(const model::Model& m, const std::string& prefix) {
  std::vector<int> cols;
  for (std::size_t i = 0; i < m.element_channels.size(); ++i)
    if (m.element_channels[i].name.rfind(prefix, 0) == 0 &&
        m.element_channels[i].name.find(".force.veh.") != std::string::npos)
      cols.push_back(static_cast<int>(i));
  return cols;
}

Vec3 sum_of(const std::vector<int>& cols, const model::Data& d) {
  Vec3 total = Vec3::Zero();
  for (std::size_t j = 0; j < cols.size(); ++j) total[static_cast<int>(j % 3)] += d.element_out[cols[j]];
  return total;
}

// The 50th male on the ready-made seat (tests/data/scenarios/seated_50th.yaml), settled for 2 s: the
// slowest mode, the thighs turning about their axes on the hips' soft rotation and ab/adduction
// (docs/joint-restraints.md [Le], [Am]) with the shanks swinging, is below 1.5e-3 rad/s by then.
struct Seated {
  scenario::Scenario sc;
  sim::SettleResult st;
};
const Seated& seated_50th() {
  static const Seated s = [] {
    Seated out{scenario::load_file(std::string(OCCUSIM_SOURCE_DIR) + "/tests/data/scenarios/seated_50th.yaml"), {}};
    out.st = sim::settle(out.sc.model, sim::Options{}, {2.0, 10.0});
    return out;
  }();
  return s;
}

TEST(SeatedEquilibrium, SeatForcesBalanceTheWeightAfterSettling) {
  const model::Model& m = seated_50th().sc.model;
  const sim::SettleResult& st = seated_50th().st;
  ASSERT_TRUE(st.run.completed()) << st.run.message;
  sim::Options o;
  o.duration = 0.1;
  o.output_rate = 100.0;
  const std::vector<int> force_columns = force_columns_of(m, "seat.");  // seat.<surface>.force.veh.{x,y,z}
  ASSERT_EQ(force_columns.size() % 3, 0u);
  ASSERT_GE(force_columns.size(), 3u);
  const double weight = m.total_mass() * m.gravity_I.z();
  double max_speed = 0.0;
  Vec3 total_last = Vec3::Zero();
  const auto r = sim::run(m, st.state, o, [&](const model::State& s, const model::Data& d) {
    total_last = sum_of(force_columns, d);
    max_speed = std::max(max_speed, s.u.cwiseAbs().maxCoeff());
  });
  ASSERT_TRUE(r.completed()) << r.message;
  // SAE z down: the seat pushes the occupant up with -W; nothing else carries it here.
  EXPECT_NEAR(total_last.z(), -weight, 0.01 * weight);
  EXPECT_NEAR(total_last.x(), 0.0, 0.01 * weight);
  EXPECT_NEAR(total_last.y(), 0.0, 0.01 * weight);
  // rad/s or m/s: at rest (the seat's stick-slip friction holds it; what remains, ~1e-3, is the
  // settling run's last decay of the slow arm and leg modes; regularized friction crept at ~1e-2)
  EXPECT_LT(max_speed, 3e-3);
}

// Value of the element channel `name` at the state s.
double channel_at(const model::Model& m, const model::State& s, const std::string& name) {
  model::Data d(m);
  dynamics::forward_dynamics(m, s, d);
  return d.element_out[test::element_channel(m, name)];
}

// The arms are held by muscle tone (`neutral_deg: hold` with Gomi & Osu's postural stiffness,
// docs/joint-restraints.md [GO]): settled, the shoulders and elbows keep the seated posture within
// 2 deg. Relaxed in that posture (`neutral_deg: initial`) they sagged 14 and 17 deg under gravity.
TEST(SeatedEquilibrium, HeldArmsKeepTheirSeatedPosture) {
  const model::Model& m = seated_50th().sc.model;
  const sim::SettleResult& st = seated_50th().st;
  ASSERT_TRUE(st.run.completed()) << st.run.message;
  const model::State start = model::initial_state(m);
  for (const char* channel : {"joint_restraint.shoulder_left.flexion.angle", "joint_restraint.shoulder_right.flexion.angle",
                              "joint_restraint.elbow_left.angle1.angle", "joint_restraint.elbow_right.angle1.angle"})
    EXPECT_NEAR(channel_at(m, st.state, channel), channel_at(m, start, channel), 2.0) << channel;  // deg
}

// The seat pan's stiffness is chosen for the seated occupant's vertical resonance of about 4 Hz that
// seat transmissibility studies report for cushioned seats (docs/seat.md [Z]). The heave of the
// mass the pan carries on the pan's springs, f = sqrt(k_pan / m_pan) / 2 pi, with m_pan = the settled
// pan force / g, lies within 15 % of 4 Hz. (This isolates the pan: in a free vibration of the whole
// model the heave couples with the seat back's friction and the joints' dampers.)
TEST(SeatedEquilibrium, HeaveFrequencyOnThePanIsAboutFourHertz) {
  const model::Model& m = seated_50th().sc.model;
  const sim::SettleResult& st = seated_50th().st;
  ASSERT_TRUE(st.run.completed()) << st.run.message;
  sim::Options o;
  o.duration = 0.01;
  o.output_rate = 100.0;
  int pan = -1;
  for (std::size_t i = 0; i < m.seat.surfaces.size(); ++i)
    if (m.seat.surfaces[i].name == "pan") pan = static_cast<int>(i);
  ASSERT_GE(pan, 0);
  double k_pan = 0.0;  // the pan's springs act in parallel on the occupant
  for (const auto& sp : m.seat.springs)
    if (sp.surface == pan) k_pan += sp.law.stiffness;
  const Vec3 normal = m.seat.surfaces[static_cast<std::size_t>(pan)].normal_V;
  double pan_normal_force = 0.0;
  const auto r = sim::run(m, st.state, o, [&](const model::State&, const model::Data& d) {
    pan_normal_force = d.element_out.segment<3>(m.seat.surfaces[static_cast<std::size_t>(pan)].channel_offset).dot(normal);
  });
  ASSERT_TRUE(r.completed()) << r.message;
  const double m_pan = pan_normal_force / m.gravity_I.norm();
  const double f = std::sqrt(k_pan / m_pan) / (2.0 * std::acos(-1.0));
  EXPECT_GT(m_pan, 0.5 * m.total_mass());  // most of the occupant sits on the pan
  EXPECT_NEAR(f, 4.0, 0.6) << "pan carries " << m_pan << " kg on " << k_pan << " N/m";
}

// The sled test's seat and two belts (scenarios/sled-test.yaml), the shoulder belt pretensioned.
model::Model sled_occupant(double shoulder_pretension) {
  const scenario::Scenario sc =
      scenario::load_file(std::string(OCCUSIM_SOURCE_DIR) + "/scenarios/sled-test.yaml");
  model::Model m = sc.model;
  m.belts[0].pretension = shoulder_pretension;
  m.belts[0].slack = 0.0;
  EXPECT_TRUE(setup::fit_elements(m).empty());
  return m;
}

sim::Options settle_integrator() {
  sim::Options o;
  o.duration = 0.1;
  o.output_rate = 100.0;
  return o;
}

// Belts are buckled on the settled occupant (docs/belts.md "Fitting after settling"): after
// settling in two phases (unbuckled, then against the pretensioned shoulder belt), seat and belt
// forces together balance the weight within 1 %, nothing moves (the seat's stick-slip friction
// holds it), the shoulder belt's tension lies between 0 and its pretension, and the slack-0 lap belt
// is just taut on the final posture.
TEST(SeatedEquilibrium, BeltsFittedAfterSettlingHoldTheOccupantInEquilibrium) {
  const double pretension = 150.0;  // N
  const model::Model m = sled_occupant(pretension);
  const sim::SettleResult st = sim::settle(m, settle_integrator(), {1.0, 10.0, true});
  ASSERT_TRUE(st.run.completed()) << st.run.message;
  EXPECT_EQ(st.phases, 2);  // unbuckled, then against the pretensioned belt
  model::Model still = st.model;
  still.vehicle = model::VehiclePulse{};
  const auto seat = force_columns_of(still, "seat.");
  const auto belts = force_columns_of(still, "belt.");
  ASSERT_FALSE(seat.empty());
  ASSERT_EQ(belts.size(), 3u * (3 + 3));  // three body points on each belt
  const double weight = still.total_mass() * still.gravity_I.z();
  Vec3 support = Vec3::Zero();
  double max_speed = 0.0, shoulder_t = 0.0, lap_strain = 1.0;
  const int shoulder_tension = still.belts[0].channels.tension, lap_strain_col = still.belts[1].channels.strain;
  const auto r = sim::run(still, st.state, settle_integrator(), [&](const model::State& s, const model::Data& d) {
    support = sum_of(seat, d) + sum_of(belts, d);
    max_speed = std::max(max_speed, s.u.cwiseAbs().maxCoeff());
    shoulder_t = d.element_out[shoulder_tension];
    if (s.t == 0.0) lap_strain = d.element_out[lap_strain_col];
  });
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_NEAR(support.z(), -weight, 0.01 * weight);
  EXPECT_NEAR(support.x(), 0.0, 0.01 * weight);
  EXPECT_NEAR(support.y(), 0.0, 0.01 * weight);
  EXPECT_LT(max_speed, 1e-2);
  // The pretension relaxes as the belt draws the torso into the seat back and twists it about the
  // lumbar joint (19 N m/rad, docs/joint-restraints.md [Ko]): 1.1 mm of webbing stretch is all
  // that 150 N holds, so it ends near zero.
  EXPECT_GE(shoulder_t, 0.0);
  EXPECT_LT(shoulder_t, pretension);
  EXPECT_NEAR(lap_strain, 0.0, 1e-9);  // the lap belt (slack 0): fitted just taut on the final posture
}

// Without fitting, the reference lengths stay those of the unsettled posture: the occupant sinks
// into the seat while belted, so at t = 0 the lap belt is no longer at zero strain; with fitting
// it is, and the settled posture is that of the seat alone (the belts were unbuckled).
TEST(SeatedEquilibrium, FittingMeasuresBeltLengthsOnTheSettledPosture) {
  const model::Model m = sled_occupant(0.0);
  const sim::SettleResult fitted = sim::settle(m, settle_integrator(), {1.0, 10.0, true});
  const sim::SettleResult as_given = sim::settle(m, settle_integrator(), {1.0, 10.0, false});
  ASSERT_TRUE(fitted.run.completed() && as_given.run.completed());
  EXPECT_EQ(fitted.phases, 1);
  for (std::size_t i = 0; i < m.belts.size(); ++i) {
    model::Data d(fitted.model);
    test::kinematics_at(fitted.model, fitted.state, d);
    const double settled_length = forces::belt_length(fitted.model.belts[i], d);
    EXPECT_NEAR(fitted.model.belts[i].reference_length, settled_length, 1e-12);
    EXPECT_EQ(as_given.model.belts[i].reference_length, m.belts[i].reference_length);
    EXPECT_GT(std::abs(settled_length - m.belts[i].reference_length), 1e-4) << m.belts[i].name;
  }
}

}  // namespace
}  // namespace occusim
