// The runaway-energy check (sim/energy_guard.cpp, docs/reliability.md): the relative kinetic energy
// against its analytic value for a falling box, a physical run (free fall for 2 s) stays under the
// bound, and the guard trips just above the documented bound
//   T_max = 10 (sqrt(T0 + 1/2 M (3 m/s)^2) + sqrt(M/2) * integral of A dt)^2.
#include <gtest/gtest.h>
#include "../support/small_models.hpp"

#include <cmath>

#include "occusim/dynamics/kinematics.hpp"
#include "occusim/sim/channels.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/system.hpp"
#include "occusim/math/units.hpp"

namespace occusim {
namespace {

using units::kStandardGravity;

scenario::Scenario falling_box(double duration) {
  return scenario::load_string("duration: " + std::to_string(duration) + R"(
segments:
  - {name: box, parent: vehicle, joint: {type: free}, mass: 2, inertia: [0.1, 0.2, 0.3]}
)",
                               "box.yaml");
}

TEST(EnergyGuard, FreeFallCompletesAndRelativeEnergyIsHalfMVSquared) {
  const auto sc = falling_box(2.0);
  double t_last = 0.0, energy_last = 0.0;
  const sim::Result r = sim::run(sc.model, sc.run, [&](const model::State& s, const model::Data& d) {
    t_last = s.t;
    energy_last = sim::relative_kinetic_energy(sc.model, d).total;
  });
  ASSERT_TRUE(r.completed()) << r.message;
  ASSERT_DOUBLE_EQ(t_last, 2.0);
  const double v = kStandardGravity * t_last;  // free fall from rest, no rotation
  EXPECT_NEAR(energy_last, 0.5 * 2.0 * v * v, 1e-6 * energy_last);
}

// Kinematics of the box at rest at t = 0, with the guard started there.
struct Fixture {
  scenario::Scenario sc = falling_box(1.0);
  model::Data d{sc.model};
  sim::EnergyGuard guard;
  sim::Result r;
  Fixture() {
    const model::State s = model::initial_state(sc.model);
    test::kinematics_at(sc.model, s, d);
    EXPECT_TRUE(guard.check(sc.model, d, 0.0, r));  // the first call starts the guard
  }
};

TEST(EnergyGuard, TripsJustAboveTheDocumentedBoundNamingTheSegment) {
  const double dt = 0.01, mass = 2.0;
  // At rest the frame acceleration bound A is |g|; over dt the bound speed grows by g dt.
  const double bound = 10.0 * std::pow(std::sqrt(0.5 * mass * 9.0) + std::sqrt(mass / 2.0) * kStandardGravity * dt, 2);
  const double v_at_bound = std::sqrt(2.0 * bound / mass);
  {
    Fixture f;
    f.d.seg[0].v_IG = Vec3(0.99 * v_at_bound, 0, 0);
    EXPECT_TRUE(f.guard.check(f.sc.model, f.d, dt, f.r)) << f.r.message;
    EXPECT_TRUE(f.r.completed());
  }
  Fixture f;
  f.d.seg[0].v_IG = Vec3(1.01 * v_at_bound, 0, 0);
  EXPECT_FALSE(f.guard.check(f.sc.model, f.d, dt, f.r));
  EXPECT_EQ(f.r.outcome, sim::Outcome::RunawayEnergy);
  EXPECT_DOUBLE_EQ(f.r.t_end, dt);
  EXPECT_NE(f.r.message.find("segment \"box\""), std::string::npos) << f.r.message;
  EXPECT_NE(f.r.message.find("t = 0.01 s"), std::string::npos) << f.r.message;
}

TEST(EnergyGuard, NotANumberIsLeftToTheNonFiniteCheck) {
  Fixture f;
  f.d.seg[0].v_IG = Vec3(std::nan(""), 0, 0);
  EXPECT_TRUE(f.guard.check(f.sc.model, f.d, 0.01, f.r));
}

}  // namespace
}  // namespace occusim

namespace occusim {
namespace {

// Issue 18, item 5 (review): the row itself is checked. sim::sample_finite throws naming the
// first channel that is not finite, and a run whose observer throws it stops there, NonFinite,
// with that channel and that sample's time, keeping only the samples before it and calling the
// observer no more. The break at 19.6 ms falls inside a Dopri5 step (1 ms, ten samples): the
// second review found the Dopri5 loop went on emitting the step's later samples.
void expect_stop_at_the_broken_sample(sim::Options::Method method) {
  auto sc = falling_box(0.05);
  sc.run.method = method;
  const auto channels = sim::channel_list(sc.model, sc.channels);
  std::vector<double> row(channels.size());
  int kept = 0, calls = 0;
  const sim::Result r = sim::run(sc.model, sc.run, [&](const model::State& s, const model::Data& d) {
    ++calls;
    model::Data broken = d;
    if (s.t >= 0.01955) broken.seg[0].a_IO.x() = std::numeric_limits<double>::infinity();  // from 19.6 ms on
    sim::sample_finite(sc.model, sc.channels, s, broken, channels, row);
    ++kept;
  });
  EXPECT_EQ(r.outcome, sim::Outcome::NonFinite);
  EXPECT_NEAR(r.t_end, 0.0196, 1e-12);
  EXPECT_NE(r.message.find("t = 0.0196 s: output channel "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(".acc."), std::string::npos) << r.message;  // the joint origin's acceleration
  EXPECT_NE(r.message.find("is not finite"), std::string::npos) << r.message;
  EXPECT_EQ(kept, 196);  // 0..19.5 ms at the default 10 kHz
  EXPECT_EQ(calls, 197);  // and the broken one: none after it
}

TEST(FiniteOutput, ObserverThatFindsANonFiniteRowStopsTheRunThereDopri5) {
  expect_stop_at_the_broken_sample(sim::Options::Method::Dopri5);
}

TEST(FiniteOutput, ObserverThatFindsANonFiniteRowStopsTheRunThereRk4) {
  expect_stop_at_the_broken_sample(sim::Options::Method::Rk4);
}

}  // namespace
}  // namespace occusim
