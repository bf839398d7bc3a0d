// The seed's three examples (issue 5; scenarios/sled-test.yaml, guardrail-*.yaml, frontal-*.yaml),
// run in-process as `occusim run` runs them (load, settle, run): each completes without a warning
// and repeats bit for bit; the sled's belt and seat forces have the right sign and size and their
// impulse balances the occupant's change of momentum; the shoulder belt reduces the head's motion
// in the guard-rail impact; the lap belt alone gives the seed's "whiplash" in the frontal crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "occusim/sim/channels.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"
#include "occusim/sim/settle.hpp"
#include "occusim/math/units.hpp"

namespace occusim {
namespace {

using units::kStandardGravity;

// Every output row of a scenario's run (all channels, as the CSV holds them).
struct Trace {
  std::vector<sim::Channel> channels;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> warnings;
  bool completed = false;
  double mass = 0.0;
  std::vector<double> segment_mass;
  std::vector<std::string> segment_name;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < channels.size(); ++i)
      if (channels[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << "no channel " << name;
    return 0;
  }
  std::vector<double> series(const std::string& name) const {
    const int c = col(name);
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(r[c]);
    return v;
  }
};

Trace run_example(const std::string& file) {
  const scenario::Scenario sc = scenario::load_file(std::string(OCCUSIM_SOURCE_DIR) + "/scenarios/" + file);
  const model::Model& m = sc.model;
  Trace t;
  t.channels = sim::channel_list(m, sc.channels);
  t.mass = m.total_mass();
  for (const auto& s : m.segments) {
    t.segment_mass.push_back(s.mass);
    t.segment_name.push_back(s.name);
  }
  const sim::Options opt = sc.run;
  const sim::SettleResult st = sim::settle(m, opt, sc.settle);
  EXPECT_TRUE(st.run.completed()) << file << ": settling: " << st.run.message;
  t.warnings = st.run.warnings;
  std::vector<double> row(t.channels.size());
  const sim::Result r = sim::run(st.model, st.state, opt, [&](const model::State& s, const model::Data& d) {
    sim::sample(st.model, sc.channels, s, d, row);
    t.rows.push_back(row);
  });
  t.completed = r.completed();
  EXPECT_TRUE(r.completed()) << file << ": " << r.message;
  t.warnings.insert(t.warnings.end(), r.warnings.begin(), r.warnings.end());
  return t;
}

// The runs are shared by the tests below (each takes a fraction of a second).
const Trace& example(const std::string& file) {
  static std::map<std::string, Trace> cache;
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, run_example(file)).first;
  return it->second;
}

double peak(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double peak_abs(const std::vector<double>& v) {
  double p = 0.0;
  for (double x : v) p = std::max(p, std::abs(x));
  return p;
}

const char* const kExamples[] = {"sled-test.yaml", "guardrail-lap.yaml", "guardrail-lap-shoulder.yaml",
                                 "frontal-lap.yaml", "frontal-lap-shoulder.yaml"};

TEST(Examples, EachRunsToCompletionWithoutWarningAndRepeatsBitForBit) {
  for (const char* file : kExamples) {
    SCOPED_TRACE(file);
    const Trace& a = example(file);
    EXPECT_TRUE(a.completed);
    EXPECT_TRUE(a.warnings.empty()) << a.warnings.front();
    const Trace b = run_example(file);  // a second run: the same numbers, bit for bit (so the same CSV)
    ASSERT_EQ(a.rows.size(), b.rows.size());
    bool same = true;
    for (std::size_t i = 0; i < a.rows.size() && same; ++i)
      same = std::memcmp(a.rows[i].data(), b.rows[i].data(), a.rows[i].size() * sizeof(double)) == 0;
    EXPECT_TRUE(same);
  }
}

// ---- sled test (seed Figs. 4-7) ------------------------------------------------------------------

TEST(Examples, SledBeltAndSeatForcesHaveTheRightSignAndSize) {
  const Trace& t = example("sled-test.yaml");
  // Webbing is tension only; for a 20 g pulse and a 79 kg occupant (M a = 15 kN in all) each belt
  // carries a few kN: ATB/Hybrid III sled runs of this severity give 4-8 kN in the shoulder belt.
  for (const char* belt : {"belt.shoulder.tension", "belt.lap.tension"}) {
    const auto T = t.series(belt);
    EXPECT_GE(*std::min_element(T.begin(), T.end()), 0.0) << belt;
    EXPECT_GT(peak(T), 2000.0) << belt;
    EXPECT_LT(peak(T), 12000.0) << belt;
  }
  // The lap anchors are below the pelvis points (z down), so the webbing pulls the pelvis down: +z.
  double lap_down = 0.0;
  const auto lz = t.series("belt.lap.pelvis_front.force.veh.z");
  for (const char* p : {"hip_left", "hip_right"}) {
    const auto z = t.series(std::string("belt.lap.") + p + ".force.veh.z");
    EXPECT_GE(*std::min_element(z.begin(), z.end()), -1e-9) << p;
    lap_down = std::max(lap_down, peak(z));
  }
  EXPECT_GT(lap_down, 300.0);
  EXPECT_GE(*std::min_element(lz.begin(), lz.end()), -1e-9);
  // The seat pan pushes up (-z) on the occupant, never pulls; at rest it carries most of the weight.
  const auto pan = t.series("seat.pan.force.veh.z");
  EXPECT_LE(peak(pan), 1e-9);
  EXPECT_LT(pan.front(), -0.5 * t.mass * kStandardGravity);
  EXPECT_GT(pan.front(), -1.05 * t.mass * kStandardGravity);
}

// Newton's second law for the whole occupant in the inertial frame R:
//   d/dt sum_k m_k v_k = F_ext,   F_ext = sum of belt forces on body points + seat-surface forces
//                                        + plane forces + M g   (joint restraints and segment
//                                        contacts are internal: they cancel pairwise)
// so the occupant's momentum change over the run equals the impulse of F_ext. Relative to the sled
// (velocity v_V, no rotation here) P_rel = P - M v_V and dP_rel/dt = F_ext - M a_V: the same balance
// with the sled's pseudo-force. Both sides come from independent channels: segment velocities
// (kinematics) against element force channels. The impulse is integrated by the trapezoidal rule at
// the 10 kHz output rate: with forces that vary over ~10 ms its error is ~(0.1 ms / 10 ms)^2 / 12,
// about 1e-5 relative; the run's own error is set by rtol 1e-6. The tolerance, 0.1 % of M dv_sled
// (0.6 N s of 618 N s), is 20 times the mismatch found (0.03 N s in x) and far below any missing
// force: leaving out the seat back alone would miss 139 N s in x.
TEST(Examples, SledImpulseOfBeltSeatAndGravityBalancesTheOccupantsMomentum) {
  const Trace& t = example("sled-test.yaml");
  // belt.<b>.<point>.force.veh.* (body points only) and seat.<surface>.force.veh.* (the surface's
  // total, springs' normal and friction forces included). The sled scenario has no planes.
  std::vector<int> force_cols;
  for (std::size_t i = 0; i < t.channels.size(); ++i) {
    const std::string& n = t.channels[i].name;
    ASSERT_NE(n.rfind("plane.", 0), 0u) << "planes would be external forces too: add them";
    if ((n.rfind("belt.", 0) == 0 || n.rfind("seat.", 0) == 0) && n.find(".force.veh.") != std::string::npos)
      force_cols.push_back(static_cast<int>(i));
  }
  ASSERT_GE(force_cols.size(), 3u * 6u);  // 3 shoulder points, 3 lap points, the seat surfaces
  const int time = t.col("time");
  std::vector<int> vel_cols;  // SEGMENT.cg.vel.inertial.{x,y,z}, segment by segment
  for (const auto& name : t.segment_name)
    for (const char* a : {"x", "y", "z"}) vel_cols.push_back(t.col(name + ".cg.vel.inertial." + a));
  const auto momentum = [&](const std::vector<double>& row) {
    Vec3 p = Vec3::Zero();
    for (std::size_t k = 0; k < t.segment_name.size(); ++k)
      for (int a = 0; a < 3; ++a) p[a] += t.segment_mass[k] * row[vel_cols[3 * k + a]];
    return p;
  };
  const auto force = [&](const std::vector<double>& row) {
    Vec3 f(0.0, 0.0, t.mass * kStandardGravity);  // gravity, inertial z down (the sled does not rotate: axes agree)
    for (int c : force_cols) f[t.channels[c].name.back() - 'x'] += row[c];
    return f;
  };
  Vec3 impulse = Vec3::Zero();
  for (std::size_t i = 1; i < t.rows.size(); ++i)
    impulse += 0.5 * (t.rows[i][time] - t.rows[i - 1][time]) * (force(t.rows[i]) + force(t.rows[i - 1]));
  const Vec3 dp = momentum(t.rows.back()) - momentum(t.rows.front());
  const double scale = t.mass * 7.85;  // M dv_sled
  EXPECT_LT(dp.x(), -0.9 * scale);     // the occupant is stopped with the sled
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(dp[a], impulse[a], 0.001 * scale) << "xyz"[a];
    RecordProperty(std::string("momentum_change_") + "xyz"[a], std::to_string(dp[a]));
    RecordProperty(std::string("impulse_") + "xyz"[a], std::to_string(impulse[a]));
  }
}

// ---- guard rail (seed Figs. 8-10) ----------------------------------------------------------------

// Largest horizontal distance of the head from its position at t = 0, relative to the vehicle.
double head_excursion(const Trace& t) {
  const auto x = t.series("head.cg.pos.veh.x"), y = t.series("head.cg.pos.veh.y");
  double e = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) e = std::max(e, std::hypot(x[i] - x[0], y[i] - y[0]));
  return e;
}

TEST(Examples, GuardRailShoulderBeltReducesTheHeadExcursion) {
  const double lap = head_excursion(example("guardrail-lap.yaml"));
  const double both = head_excursion(example("guardrail-lap-shoulder.yaml"));
  RecordProperty("head_excursion_lap_mm", std::to_string(1e3 * lap));
  RecordProperty("head_excursion_lap_shoulder_mm", std::to_string(1e3 * both));
  EXPECT_GT(lap, 0.05);  // the impact moves the head (a test that could not fail otherwise)
  EXPECT_LT(both, 0.8 * lap) << "lap " << lap << " m, lap + shoulder " << both << " m";
}

// ---- frontal collision (seed Fig. 11) ------------------------------------------------------------

struct Whiplash {
  double pitch_deg, pitch_rate, excursion;
};

// Forward pitch of the head relative to the chest from its settled value (beta about y, SAE axes:
// positive = rearward, so forward is beta0 - beta), the largest head angular speed about its y axis,
// and the largest forward travel of the head's mass centre relative to the vehicle.
Whiplash whiplash(const Trace& t) {
  const auto x = t.series("head.cg.pos.veh.x");
  const auto beta = t.series("head.angle.upper_torso.beta");
  double forward = 0.0;
  for (double b : beta) forward = std::max(forward, beta.front() - b);
  return {forward, peak_abs(t.series("head.angvel.local.y")), peak(x) - x.front()};
}

// The seed's conclusion: with the lap belt alone the head whips forward. Each measure must be at
// least 1.3 times the lap + shoulder value: the belt and seat values are documented estimates
// (docs/belts.md, docs/seat.md), so a few tens of percent is what a change of them could move, and
// 1.3 is still a difference nobody would call noise.
TEST(Examples, FrontalLapBeltAloneWhipsTheHeadMoreThanLapAndShoulder) {
  const Whiplash lap = whiplash(example("frontal-lap.yaml"));
  const Whiplash both = whiplash(example("frontal-lap-shoulder.yaml"));
  for (const auto& [name, w] : {std::pair{"lap", lap}, std::pair{"lap_shoulder", both}}) {
    RecordProperty(std::string(name) + "_pitch_deg", std::to_string(w.pitch_deg));
    RecordProperty(std::string(name) + "_pitch_rate_rad_s", std::to_string(w.pitch_rate));
    RecordProperty(std::string(name) + "_excursion_m", std::to_string(w.excursion));
  }
  EXPECT_GT(both.pitch_deg, 10.0);  // the head does pitch forward with both belts (the test can fail)
  EXPECT_GT(lap.pitch_deg, 1.3 * both.pitch_deg) << lap.pitch_deg << " vs " << both.pitch_deg << " deg";
  EXPECT_GT(lap.pitch_rate, 1.3 * both.pitch_rate) << lap.pitch_rate << " vs " << both.pitch_rate << " rad/s";
  EXPECT_GT(lap.excursion, 1.3 * both.excursion) << lap.excursion << " vs " << both.excursion << " m";
}

}  // namespace
}  // namespace occusim
