// Belt physics runs (issue 3.2), each against an independent result: the analytic time a slack
// belt is taken up and the half-period it stays taut (omega = sqrt(k / (L0 m))); tension-only with
// a damped belt; the period of a mass between two pretensioned belts; energy conservation with an
// elastic belt; the load limiter's cap and the payout of an ideal rigid-plastic limiter; the
// tension after a pretensioner's retraction; the belted 50th male on the 20 g sled.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../support/small_models.hpp"
#include "occusim/dynamics/kinematics.hpp"
#include "occusim/forces/belt.hpp"
#include "occusim/setup/fit_elements.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"
#include "occusim/math/units.hpp"

namespace occusim {
namespace {

using units::kPi;

using test::free_body;

// A belt from a vehicle anchor to the mass centre of segment 0.
model::Belt tether(const std::string& name, const Vec3& anchor, double stiffness) {
  model::Belt b;
  b.name = name;
  b.points = {{-1, anchor, ""}, {0, Vec3::Zero(), ""}};
  b.stiffness = stiffness;
  return b;
}

// One body on belts, no gravity: build, reference lengths, channels.
model::Model body_on_belts(double mass, const Vec3& p0, const Vec3& v0, std::vector<model::Belt> belts) {
  model::Model m;
  m.segments.push_back(free_body("bob", mass, p0, v0));
  m.gravity_I.setZero();
  m = model::build(m);
  m.belts = std::move(belts);
  EXPECT_TRUE(setup::fit_elements(m).empty());
  model::finalize_elements(m);
  return m;
}

sim::Options belt_options(double duration, double rate) { return test::tight_options(duration, rate); }

struct BeltSample {
  double t;
  double tension, strain, payout;
  Vec3 x, v;  // position and velocity of body 0 (vehicle = inertial here)
};

std::vector<BeltSample> run(const model::Model& m, const sim::Options& o) {
  std::vector<BeltSample> out;
  const model::Belt& b = m.belts[0];
  const auto r = sim::run(m, o, [&](const model::State& s, const model::Data& d) {
    const auto& c = b.channels;
    const auto& v = d.element_out;
    out.push_back({s.t, v[c.tension], v[c.strain], c.payout >= 0 ? v[c.payout] : 0.0, d.seg[0].p_IG, d.seg[0].v_IG});
  });
  EXPECT_TRUE(r.completed()) << r.message;
  return out;
}

// Times where f changes sign from `from_negative` side, linearly interpolated between samples.
std::vector<double> crossings(const std::vector<BeltSample>& s, double BeltSample::*f, bool upward) {
  std::vector<double> t;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double a = s[i - 1].*f, b = s[i].*f;
    if (upward ? (a <= 0.0 && b > 0.0) : (a > 0.0 && b <= 0.0))
      t.push_back(s[i - 1].t + (s[i].t - s[i - 1].t) * a / (a - b));
  }
  return t;
}

// Anchor at the origin, body 0.5 m ahead moving away at v; slack s. Taut when L = 0.5 + v t reaches
// L0 = 0.5 + s: t* = s / v. Taut, the stretch x obeys m x'' = -(k / L0) x: a half sine of
// duration pi / omega, omega = sqrt(k / (L0 m)), peak tension v sqrt(m k / L0); it leaves at -v.
TEST(BeltPhysics, SlackTakenUpAtAnalyticTimeThenHalfOscillation) {
  const double mass = 10.0, k = 1.0e4, v = 2.0, slack = 0.1;
  model::Belt b = tether("tether", Vec3::Zero(), k);
  b.slack = slack;
  const model::Model m = body_on_belts(mass, Vec3(0.5, 0, 0), Vec3(v, 0, 0), {b});
  const double L0 = 0.5 + slack, omega = std::sqrt(k / (L0 * mass)), t_taut = slack / v;
  const auto s = run(m, belt_options(0.2, 20000.0));
  const auto on = crossings(s, &BeltSample::strain, true), off = crossings(s, &BeltSample::strain, false);
  ASSERT_EQ(on.size(), 1u);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_NEAR(on[0], t_taut, 1e-7);
  EXPECT_NEAR(off[0] - on[0], kPi / omega, 2e-6);
  double peak = 0.0;
  for (const BeltSample& x : s) {
    EXPECT_GE(x.tension, 0.0);
    if (x.t < on[0] || x.t > off[0]) {
      EXPECT_EQ(x.tension, 0.0) << "slack at t = " << x.t;
    } else if (x.t > on[0] + 1e-9 && x.t < off[0] - 1e-9) {
      EXPECT_GT(x.tension, 0.0) << "taut at t = " << x.t;
    }
    peak = std::max(peak, x.tension);
  }
  EXPECT_NEAR(peak, v * std::sqrt(mass * k / L0), 1e-4 * peak);
  EXPECT_NEAR(s.back().v.x(), -v, 1e-7);  // elastic: it leaves as fast as it came
}

// With damping, the damper would pull (T_el + c de/dt < 0) on the way back before the strain is
// zero: the belt must carry no tension there. The body then moves back toward the anchor.
TEST(BeltPhysics, DampedBeltNeverPushes) {
  const double mass = 10.0, k = 1.0e4, v = 2.0, L0 = 0.6;
  model::Belt b = tether("tether", Vec3::Zero(), k);
  b.slack = 0.1;
  b.damping = 0.4 * std::sqrt(k / L0 * mass) * L0;  // 20 % of critical, in N s per unit strain rate
  const model::Model m = body_on_belts(mass, Vec3(0.5, 0, 0), Vec3(v, 0, 0), {b});
  const auto s = run(m, belt_options(0.3, 20000.0));
  int clamped = 0;
  for (const BeltSample& x : s) {
    EXPECT_GE(x.tension, 0.0) << "t = " << x.t;
    if (x.strain > 1e-6 && x.tension == 0.0 && x.v.x() < 0.0) ++clamped;
  }
  EXPECT_GT(clamped, 10);  // the tension-only clamp acted while the webbing was still stretched
  EXPECT_LT(s.back().v.x(), -0.5);       // moving back toward the anchor ...
  EXPECT_GT(s.back().v.x(), -v);         // ... slower than it came (damping dissipated energy)
  EXPECT_EQ(s.back().tension, 0.0);
  EXPECT_LT(s.back().strain, 0.0);
}

// Between two pretensioned belts along x, m x'' = -(k / L0_1 + k / L0_2) x exactly (T linear in L).
TEST(BeltPhysics, MassBetweenTwoPretensionedBeltsOscillatesAtSqrtKeffOverM) {
  const double mass = 10.0, k = 1.0e4, P = 500.0, v0 = 0.5;
  model::Belt left = tether("left", Vec3(-0.5, 0, 0), k), right = tether("right", Vec3(0.5, 0, 0), k);
  left.pretension = right.pretension = P;
  const model::Model m = body_on_belts(mass, Vec3::Zero(), Vec3(v0, 0, 0), {left, right});
  const double L0 = 0.5 / (1.0 + P / k);
  EXPECT_NEAR(m.belts[0].reference_length, L0, 1e-15);
  const double omega = std::sqrt(2.0 * k / L0 / mass), period = 2.0 * kPi / omega;
  std::vector<BeltSample> s = run(m, belt_options(3.2 * period, 20000.0));
  for (BeltSample& x : s) x.strain = x.x.x();  // reuse the field: crossings of the position
  const auto up = crossings(s, &BeltSample::strain, true);
  ASSERT_GE(up.size(), 3u);
  EXPECT_NEAR(up[2] - up[1], period, 1e-7 * period);
  EXPECT_NEAR(up[1] - up[0], period, 1e-7 * period);
  double amplitude = 0.0, least_tension = 1e9;
  for (const BeltSample& x : s) {
    amplitude = std::max(amplitude, x.x.x());
    least_tension = std::min(least_tension, x.tension);
  }
  EXPECT_NEAR(amplitude, v0 / omega, 1e-6 * v0 / omega);
  EXPECT_GT(least_tension, 0.0);  // taut throughout
}

// Elastic energy k (L - L0)^2 / (2 L0) of a taut linear belt, from the point positions in d.
double belt_energy(const model::Belt& b, const model::Data& d) {
  double L = 0.0;
  Vec3 prev = Vec3::Zero();
  for (std::size_t i = 0; i < b.points.size(); ++i) {
    const auto& pt = b.points[i];
    const Vec3 p = pt.on_body() ? Vec3(d.seg[pt.segment].p_IG + d.seg[pt.segment].R_IK * pt.p)
                                : Vec3(d.vehicle.p_IV + d.vehicle.R_IV * pt.p);
    if (i > 0) L += (p - prev).norm();
    prev = p;
  }
  const double stretch = std::max(0.0, L - b.reference_length);
  return b.stiffness * stretch * stretch / (2.0 * b.reference_length);
}

// Two tumbling bodies under gravity on one webbing through three body points (points off the mass
// centres, so the belt also exerts couples): kinetic + gravity + belt energy is constant.
TEST(BeltPhysics, EnergyIsConservedWithAnElasticBelt) {
  model::Model m;
  m.segments.push_back(free_body("a", 8.0, Vec3(0.3, -0.1, 0.2), Vec3(0.5, -0.3, 0.2)));
  m.segments.push_back(free_body("c", 5.0, Vec3(0.2, 0.3, -0.1), Vec3(-0.4, 0.2, 0.6)));
  m.segments[0].u0.tail<3>() = Vec3(3.0, -2.0, 1.0);
  m.segments[1].u0.tail<3>() = Vec3(-1.0, 4.0, 2.5);
  m = model::build(m);
  model::Belt b;
  b.name = "web";
  b.points = {{-1, Vec3(-0.4, -0.5, -0.3), ""}, {0, Vec3(0.05, 0.1, -0.02), ""}, {1, Vec3(-0.04, 0.02, 0.08), ""},
              {0, Vec3(0.1, -0.06, 0.03), ""}, {-1, Vec3(-0.3, 0.6, -0.4), ""}};
  b.stiffness = 2.0e4;
  b.pretension = 200.0;
  m.belts.push_back(b);
  EXPECT_TRUE(setup::fit_elements(m).empty());
  model::finalize_elements(m);
  std::vector<double> energy;
  double scale = 0.0, most = 0.0;
  const auto r = sim::run(m, belt_options(0.5, 2000.0), [&](const model::State&, const model::Data& d) {
    const double T = dynamics::kinetic_energy(m, d);
    energy.push_back(T + dynamics::potential_energy(m, d) + belt_energy(m.belts[0], d));
    scale = std::max(scale, T);
    most = std::max(most, d.element_out[m.belts[0].channels.tension]);
  });
  ASSERT_TRUE(r.completed()) << r.message;
  ASSERT_GT(scale, 5.0);       // it really moves
  ASSERT_GT(most, 2.0 * 200);  // and the belt works
  for (double e : energy) EXPECT_NEAR(e, energy.front(), 1e-8 * scale);
}

// Load limiter: the body (mass m, speed v away from the anchor) stretches the belt until the
// tension reaches the cap F at strain e_c = F / k, with speed v1^2 = v^2 - (k / L0) (e_c L0)^2 / m;
// an ideal rigid-plastic limiter then holds T = F while the body travels d = m v1^2 / (2 F), so
// L = (1 + e_c)(L0 + w) gives the payout w = d / (1 + e_c). The regularized limiter exceeds F by
// payout_damping * (payout rate) <= payout_damping * v.
TEST(BeltPhysics, LoadLimiterCapsTensionAndPaysOutTheRigidPlasticLength) {
  const double mass = 40.0, k = 1.4e5, v = 6.0, F = 4000.0, L0 = 1.0;
  const double e_c = F / k, v1_sq = v * v - (k / L0) * (e_c * L0) * (e_c * L0) / mass;
  const double payout = mass * v1_sq / (2.0 * F) / (1.0 + e_c);
  for (double c_payout : {1.0, 10.0}) {
    SCOPED_TRACE("payout_damping " + std::to_string(c_payout));
    model::Belt b = tether("limited", Vec3::Zero(), k);
    b.limiter = {F, c_payout};
    const model::Model m = body_on_belts(mass, Vec3(L0, 0, 0), Vec3(v, 0, 0), {b});
    sim::Options o = belt_options(0.12, 10000.0);
    o.rtol = 1e-9;
    o.atol = 1e-10;
    const auto s = run(m, o);
    double peak = 0.0, last = 0.0;
    for (const BeltSample& x : s) {
      peak = std::max(peak, x.tension);
      // Pays out, never reels in; 1e-7: dense output (rtol 1e-9) near the kink where the payout stops.
      EXPECT_GE(x.payout, last - 1e-7 * payout) << "t = " << x.t;
      last = x.payout;
    }
    EXPECT_LE(peak, F + c_payout * v);
    EXPECT_GT(peak, F);
    EXPECT_LT(s.back().tension, F);  // unloaded again at the end
    EXPECT_NEAR(s.back().payout, payout, (c_payout == 1.0 ? 0.002 : 0.02) * payout);
    EXPECT_GT(v * std::sqrt(mass * k / L0), 3.0 * F);  // without the limiter the peak would be 3.5 F
  }
}

// Pretensioner on a belt just taut on a very heavy body (it moves ~1e-7 m): the tension follows the
// retraction r(t) alone, T = k r / (L0 - r): 0 before the start, k (l/2) / (L0 - l/2) at half the
// time (smooth step), k l / (L0 - l) from start + duration on.
TEST(BeltPhysics, PretensionerRetractsTheGivenLengthOverTheGivenTime) {
  const double k = 1.0e5, L0 = 1.0, l = 0.05;
  model::Belt b = tether("pre", Vec3::Zero(), k);
  b.pretensioner = {0.005, 0.01, l};
  const model::Model m = body_on_belts(1.0e7, Vec3(L0, 0, 0), Vec3::Zero(), {b});
  const auto s = run(m, belt_options(0.03, 1000.0));
  const auto at = [&](double t) {
    for (const BeltSample& x : s)
      if (std::abs(x.t - t) < 1e-9) return x.tension;
    ADD_FAILURE() << "no sample at " << t;
    return 0.0;
  };
  int before = 0;
  for (const BeltSample& x : s) {
    if (x.t > 0.005 + 1e-12) continue;
    EXPECT_EQ(x.tension, 0.0);
    ++before;
  }
  EXPECT_EQ(before, 6);  // samples at 0, 1, ..., 5 ms
  EXPECT_NEAR(at(0.010), k * (l / 2) / (L0 - l / 2), 1e-5 * k * l);
  for (double t : {0.015, 0.02, 0.03}) EXPECT_NEAR(at(t), k * l / (L0 - l), 1e-5 * k * l) << "t = " << t;
}

// The belted 50th male (tests/data/scenarios/belted_50th.yaml) on the 20 g sled.
const std::string kBelted = std::string(OCCUSIM_SOURCE_DIR) + "/tests/data/scenarios/belted_50th.yaml";

// Forward (x) position of the occupant's mass centre relative to the vehicle, vehicle axes [m].
double mass_centre_x(const model::Model& m, const model::Data& d) {
  Vec3 c = Vec3::Zero();
  for (std::size_t k = 0; k < m.segments.size(); ++k) c += m.segments[k].mass * (d.seg[k].p_IG - d.vehicle.p_IV);
  return (d.vehicle.R_IV.transpose() * c).x() / m.total_mass();
}

TEST(BeltPhysics, Belted50thOnTheSledIsHeldBack) {
  scenario::Scenario sc = scenario::load_file(kBelted);
  const model::Model& m = sc.model;
  const model::Belt& b = m.belts.at(0);
  sim::Options o;
  o.duration = sc.run.duration;
  o.output_rate = 1000.0;
  double peak = 0.0, first = -1.0, x0 = 0.0, excursion = 0.0;
  const auto r = sim::run(m, o, [&](const model::State& s, const model::Data& d) {
    const double T = d.element_out[b.channels.tension];
    if (first < 0.0) first = T, x0 = mass_centre_x(m, d);
    EXPECT_GE(T, 0.0) << "t = " << s.t;
    peak = std::max(peak, T);
    excursion = std::max(excursion, mass_centre_x(m, d) - x0);
  });
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(first, 0.0);  // just taut at t = 0
  // 13.4 m/s, 20 g: the belt carries kilonewtons (the seed's Fig. 5 compares shoulder belt forces
  // of this order with King's sled tests) ...
  EXPECT_GT(peak, 2000.0);
  EXPECT_LT(peak, 20000.0);
  // ... and holds the occupant back. Unbelted, nothing but gravity (along z) acts on it from outside,
  // so its mass centre moves relative to the vehicle by the pulse alone: after the 80 ms triangle
  // (dv = 0.5 * 20 g * 80 ms, centroid at 40 ms) it is dv * (t - 40 ms) ahead.
  scenario::Scenario free = sc;
  free.model.belts.clear();
  model::finalize_elements(free.model);
  double free_excursion = 0.0, free_x0 = 0.0;
  bool started = false;
  ASSERT_TRUE(sim::run(free.model, o, [&](const model::State&, const model::Data& d) {
                const double x = mass_centre_x(free.model, d);
                if (!started) free_x0 = x, started = true;
                free_excursion = std::max(free_excursion, x - free_x0);
              }).completed());
  const double dv = 0.5 * 20.0 * 9.80665 * 0.08;
  EXPECT_NEAR(free_excursion, dv * (0.1 - 0.04), 1e-5);
  EXPECT_LT(excursion, 0.5 * free_excursion);
}

}  // namespace
}  // namespace occusim
