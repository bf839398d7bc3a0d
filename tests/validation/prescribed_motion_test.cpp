// Prescribed base motion from measured histories (model/motion_history.hpp, scenario pulse units):
// a base driven by a displacement (or angle) history passes through the samples; one driven by an
// acceleration history in inertial axes has that acceleration and its trapezoidal velocity; the
// spline reproduces constant acceleration exactly and smoothing keeps a straight line straight.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "occusim/math/rotations.hpp"
#include "occusim/model/motion_history.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"
#include "occusim/math/units.hpp"

namespace fs = std::filesystem;

namespace occusim {
namespace {

using units::kPi;

// A measured-looking history every 0.5 ms, 0..150 ms: x in mm, z in mm, ry in deg, ax in g.
struct History {
  std::vector<double> t_ms, x_mm, z_mm, ry_deg, ax_g;
};
History make_history() {
  History h;
  for (int i = 0; i <= 300; ++i) {
    const double t = i * 0.5e-3;
    h.t_ms.push_back(i * 0.5);
    h.x_mm.push_back(1e3 * (0.08 * (1 - std::cos(kPi * t / 0.15)) + 0.002 * std::sin(90 * t)));
    h.z_mm.push_back(1e3 * 0.03 * std::pow(std::sin(kPi * t / 0.15), 2));
    h.ry_deg.push_back(20.0 * (1 - std::cos(kPi * t / 0.15)) / 2);
    h.ax_g.push_back(-15.0 * std::pow(std::sin(kPi * t / 0.1), 2) * (t < 0.1));
  }
  return h;
}

// In a folder of the running test's own: ctest runs the tests of this file in parallel processes.
fs::path write_csv(const History& h) {
  const fs::path dir = fs::temp_directory_path() / ("occusim_prescribed_motion_" +
                                                    std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::create_directories(dir);
  std::ofstream out(dir / "t1.csv");
  out << "t_ms,x_mm,z_mm,ry_deg,ax_g\n";
  out.precision(17);
  for (std::size_t i = 0; i < h.t_ms.size(); ++i)
    out << h.t_ms[i] << "," << h.x_mm[i] << "," << h.z_mm[i] << "," << h.ry_deg[i] << "," << h.ax_g[i] << "\n";
  return dir;
}

struct BoxSample {
  double t;
  Vec3 p, v, a_I;
  double beta_deg;
};

std::vector<BoxSample> run_box(const std::string& pulse_yaml, const fs::path& dir) {
  const std::string yaml = "duration: 0.15\noutput: {rate: 2000}\ngravity: [0, 0, 0]\n"
                           "integrator: {rtol: 1.0e-10, atol: 1.0e-12}\nvehicle:\n  pulse:\n" + pulse_yaml +
                           "segments:\n  - {name: box, parent: vehicle, joint: {type: fixed}, mass: 1, "
                           "inertia: [0.01, 0.01, 0.01]}\n";
  const scenario::Scenario sc = scenario::load_string(yaml, "motion.yaml", dir.string());
  std::vector<BoxSample> out;
  const sim::Result r = sim::run(sc.model, sc.run, [&](const model::State& s, const model::Data& d) {
    out.push_back({s.t, d.vehicle.p_IV, d.vehicle.v_IV, d.vehicle.a_IV, math::bryant_angles(d.vehicle.R_IV)[1] * 180 / kPi});
  });
  EXPECT_TRUE(r.completed()) << r.message;
  return out;
}

// Displacement input in inertial axes, with the base rotating about y: the base's inertial x and z
// and its pitch pass through the measured samples (2 kHz output = the sample times).
TEST(PrescribedMotion, DisplacementHistoryIsReproducedAtTheBase) {
  const History h = make_history();
  const fs::path dir = write_csv(h);
  const auto s = run_box("    time_unit: ms\n    axes: inertial\n    csv: t1.csv\n    time_column: t_ms\n"
                         "    x: {unit: mm, column: x_mm}\n    z: {unit: mm, column: z_mm}\n"
                         "    ry: {unit: deg, column: ry_deg}\n", dir);
  ASSERT_EQ(s.size(), h.t_ms.size());
  double worst_p = 0.0, worst_a = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    worst_p = std::max({worst_p, std::abs(s[i].p.x() - 1e-3 * (h.x_mm[i] - h.x_mm[0])),
                        std::abs(s[i].p.z() - 1e-3 * (h.z_mm[i] - h.z_mm[0]))});
    worst_a = std::max(worst_a, std::abs(s[i].beta_deg - h.ry_deg[i]));
  }
  EXPECT_LT(worst_p, 1e-8);  // m: integrator tolerance, far below the 0.1 mm resolution of such data
  EXPECT_LT(worst_a, 1e-6);  // deg
  // Velocity: the spline's derivative, close to the analytic one (not exact: interpolation error).
  const double t = s[150].t, v_exact = 0.08 * kPi / 0.15 * std::sin(kPi * t / 0.15) + 0.002 * 90 * std::cos(90 * t);
  EXPECT_NEAR(s[150].v.x(), v_exact, 1e-4);
}

// Acceleration input in g, inertial axes, base pitching: the inertial acceleration equals the
// table and the velocity its trapezoidal integral (exact for a piecewise-linear acceleration).
TEST(PrescribedMotion, AccelerationHistoryInInertialAxes) {
  const History h = make_history();
  const fs::path dir = write_csv(h);
  const auto s = run_box("    time_unit: ms\n    axes: inertial\n    csv: t1.csv\n    time_column: t_ms\n"
                         "    x: {unit: g, column: ax_g}\n    ry: {unit: deg, column: ry_deg}\n", dir);
  ASSERT_EQ(s.size(), h.t_ms.size());
  double v = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0) v += 0.5 * 9.80665 * (h.ax_g[i] + h.ax_g[i - 1]) * 0.5e-3;
    ASSERT_NEAR(s[i].a_I.x(), 9.80665 * h.ax_g[i], 1e-9) << i;
    ASSERT_NEAR(s[i].a_I.z(), 0.0, 1e-9) << i;  // no z: the rotation does not tilt it
    ASSERT_NEAR(s[i].v.x(), v, 1e-8) << i;
  }
}

TEST(PrescribedMotion, SplineReproducesConstantAccelerationAndInitialVelocity) {
  model::Table x;
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.01 * i;
    x.x.push_back(t);
    x.y.push_back(1.5 + 2.0 * t - 0.5 * 30.0 * t * t);  // v0 = 2 m/s, a = -30 m/s^2
  }
  const model::DerivedMotion d = model::acceleration_from_displacement(x, 0.0, 0.0);
  for (double a : d.acceleration.y) EXPECT_NEAR(a, -30.0, 1e-9);
  EXPECT_NEAR(d.initial_rate, 2.0, 1e-10);
  EXPECT_NEAR(d.initial_value, 1.5, 1e-15);
  // A velocity history integrates to the same motion.
  model::Table v{x.x, {}};
  for (double t : v.x) v.y.push_back(2.0 - 30.0 * t);
  const model::DerivedMotion dv = model::acceleration_from_displacement(model::displacement_from_velocity(v), 0, 0);
  for (double a : dv.acceleration.y) EXPECT_NEAR(a, -30.0, 1e-8);
  EXPECT_NEAR(dv.initial_rate, 2.0, 1e-9);
}

TEST(PrescribedMotion, SmoothingKeepsAStraightLineAndDampsNoise) {
  model::Table line, noisy;
  for (int i = 0; i <= 200; ++i) {
    line.x.push_back(1e-3 * i);
    line.y.push_back(0.5 - 3.0 * 1e-3 * i);
    noisy.x.push_back(1e-3 * i);
    noisy.y.push_back(i % 2 ? 1e-4 : -1e-4);  // Nyquist-rate noise of 0.1 mm
  }
  const model::DerivedMotion d = model::acceleration_from_displacement(line, 0.0, 0.01);
  for (double a : d.acceleration.y) EXPECT_NEAR(a, 0.0, 1e-9);
  EXPECT_NEAR(d.initial_rate, -3.0, 1e-9);
  // Raw, alternating +-0.1 mm at 1 ms is 800 m/s^2 of spurious acceleration; a 10 ms window
  // (two passes of an 11-point mean: gain of a +-1 alternation 1/121) brings it down by over 100.
  auto peak = [](const model::Table& t) {
    double m = 0;
    for (std::size_t i = 20; i + 20 < t.y.size(); ++i) m = std::max(m, std::abs(t.y[i]));
    return m;
  };
  const double raw = peak(model::acceleration_from_displacement(noisy, 0.0, 0.0).acceleration);
  const double smooth = peak(model::acceleration_from_displacement(noisy, 0.0, 0.01).acceleration);
  EXPECT_GT(raw, 100.0);
  EXPECT_LT(smooth, raw / 100.0);
}

}  // namespace
}  // namespace occusim
