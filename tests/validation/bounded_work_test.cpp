// Issue 18 (security and robustness) end to end: bounded work checked before a run (item 9), a
// bounded `compare --rate` (item 10), messages for mistakes and failures (item 14) and finite
// output samples (item 5). Each test "fails before issue 18 (commit 63ae30c)" as its comment says.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../support/cli.hpp"
#include "../support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace occusim {
namespace {

using test::Cmd;
using test::run_cli;

// A 1 kg ball resting 1 cm above a floor. Line 2 is the duration, line 3 the integrator, line 4 the
// output, so the tests know where each value is. `floor_stiffness` 1e13 forces a blow-up on impact
// (tests/data/scenarios/blowup.yaml); `extra` is appended (e.g. a belt or a pulse).
std::string ball_yaml(const std::string& duration, const std::string& integrator, const std::string& output,
                      const std::string& floor_stiffness = "1.0e5", const std::string& extra = "") {
  return "title: ball\n"
         "duration: " + duration + "\n"
         "integrator: " + integrator + "\n"
         "output: " + output + "\n"
         "segments:\n"
         "  - {name: ball, parent: vehicle, joint: {type: free}, mass: 1, inertia: [0.001, 0.001, 0.001]}\n"
         "contacts:\n"
         "  ellipsoids:\n"
         "    ball: {semi_axes: [0.05, 0.05, 0.05]}\n"
         "planes:\n"
         "  - {name: floor, point: [0, 0, 0.06], normal: [0, 0, -1], segments: [ball], law: {stiffness: " +
         floor_stiffness + "}}\n" + extra;
}

fs::path write_scenario(const fs::path& dir, const std::string& yaml) {
  const fs::path p = dir / "scenario.yaml";
  std::ofstream(p) << yaml;
  return p;
}

bool has(const Cmd& c, const std::string& s) { return c.output.find(s) != std::string::npos; }

// fails before issue 18 (commit 63ae30c): `occusim check` accepted every one of these.
TEST(BoundedWork, CheckRefusesWorkBeyondTheLimitsAtTheKeyAtFault) {
  const fs::path dir = test::fresh_temp_dir();
  const std::string rk4 = "{method: rk4, step: 1.0e-5}", out = "{rate: 1000}";
  struct Case {
    std::string duration, integrator, output, site;
  };
  for (const Case& k : {Case{"1.0e9", rk4, out, "scenario.yaml:2:11: duration: "},
                        Case{"0.2", "{method: dopri5}", "{rate: 1.0e9}", "scenario.yaml:4:16: output.rate: "},
                        Case{"0.2", "{method: dopri5, max_step: 1.0e-11}", out, "scenario.yaml:3:40: integrator.max_step: "},
                        Case{"0.2", "{method: rk4, step: 1.0e-11}", out, "scenario.yaml:3:33: integrator.step: "}}) {
    const fs::path f = write_scenario(dir, ball_yaml(k.duration, k.integrator, k.output));
    const Cmd c = run_cli("check " + f.string());
    EXPECT_EQ(c.exit_code, 2) << c.output;
    EXPECT_TRUE(has(c, k.site)) << c.output;
    EXPECT_TRUE(has(c, "--force")) << c.output;
    const Cmd forced = run_cli("check --force " + f.string());
    EXPECT_EQ(forced.exit_code, 0) << forced.output;
  }
}

// fails before issue 18 (commit 63ae30c): `check` printed no estimate.
TEST(BoundedWork, CheckPrintsTheEstimate) {
  const fs::path dir = test::fresh_temp_dir();
  const Cmd c = run_cli("check " + write_scenario(dir, ball_yaml("0.2", "{method: rk4, step: 1.0e-5}", "{rate: 1000}")).string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_TRUE(has(c, "20000 steps")) << c.output;  // 0.2 s / 1e-5 s
  EXPECT_TRUE(has(c, "201 rows x ")) << c.output;
  EXPECT_TRUE(has(c, "output")) << c.output;
  EXPECT_TRUE(has(c, "memory")) << c.output;
}

// fails before issue 18 (commit 63ae30c): the run started and spun (2e10 steps at 1e-11 s).
TEST(BoundedWork, RunRefusesBeforeWritingAnything) {
  const fs::path dir = test::fresh_temp_dir();
  const fs::path f = write_scenario(dir, ball_yaml("0.2", "{method: rk4, step: 1.0e-11}", "{rate: 1000}"));
  const Cmd c = run_cli("run -q " + f.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_TRUE(has(c, "scenario.yaml:3:33: integrator.step: ")) << c.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// fails before issue 18 (commit 63ae30c): without --force the run went ahead (1e12 output values).
TEST(BoundedWork, RunForceOverridesTheLimits) {
  const fs::path dir = test::fresh_temp_dir();
  // Blows up on impact at 45 ms, so the forced run ends soon whatever its duration.
  const fs::path f = write_scenario(dir, ball_yaml("1.0e9", "{method: rk4, step: 1.0e-5}", "{rate: 1000}", "1.0e13"));
  const Cmd refused = run_cli("run -q " + f.string() + " -o " + (dir / "refused").string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_FALSE(fs::exists(dir / "refused"));
  const Cmd forced = run_cli("run -q --force " + f.string() + " -o " + (dir / "forced").string());
  EXPECT_EQ(forced.exit_code, 3) << forced.output;
  EXPECT_TRUE(fs::exists(dir / "forced" / "channels.csv"));
}

// fails before issue 18 (commit 63ae30c): the pulse was resampled onto 2 million points (and
// `resample: 1e-12` onto 2e11, all memory).
TEST(BoundedWork, PulseResampledOntoTooManyPointsIsRefusedAtItsKey) {
  const fs::path dir = test::fresh_temp_dir();
  const std::string pulse = "vehicle:\n  pulse:\n    x: {unit: g, points: [[0, 0], [0.1, -20], [0.2, 0]], resample: 1.0e-7}\n";
  const fs::path f = write_scenario(dir, ball_yaml("0.2", "{method: rk4, step: 1.0e-5}", "{rate: 1000}", "1.0e5", pulse));
  const Cmd c = run_cli("check " + f.string());
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_TRUE(has(c, "scenario.yaml:14:68: vehicle.pulse.x.resample: ")) << c.output;
}

// Two curves for `compare`: 0..0.2 s at 1 kHz, the second from `t0`.
fs::path write_curves(const fs::path& dir, double t0) {
  std::ofstream a(dir / "a.csv"), b(dir / "b.csv");
  a << "time [s],acc [m/s^2]\n";
  b << "time [s],acc [m/s^2]\n";
  for (int i = 0; i <= 200; ++i) {
    const double t = i * 1e-3;
    a << t << "," << std::sin(30 * t) << "\n";
    b << t0 + t << "," << std::sin(30 * (t0 + t)) << "\n";
  }
  return dir;
}

// fails before issue 18 (commit 63ae30c): 2e8 resampled points, a phase search and a time warping
// of O(n^2) (hours, and 1.6e16 bytes for the warping).
TEST(BoundedWork, CompareRateIsBounded) {
  const fs::path dir = write_curves(test::fresh_temp_dir(), 0.0);
  const Cmd c = run_cli("compare " + (dir / "a.csv").string() + ":acc " + (dir / "b.csv").string() + ":acc --rate 1e9");
  EXPECT_EQ(c.exit_code, 1) << c.output;
  EXPECT_TRUE(has(c, "--rate")) << c.output;
  EXPECT_TRUE(has(c, "samples")) << c.output;
}

// fails before issue 18 (commit 63ae30c): the message spoke of a resampling interval.
TEST(BoundedWork, CompareSaysWhenTheCurvesDoNotOverlap) {
  const fs::path dir = write_curves(test::fresh_temp_dir(), 0.5);
  const Cmd c = run_cli("compare " + (dir / "a.csv").string() + ":acc " + (dir / "b.csv").string() + ":acc");
  EXPECT_EQ(c.exit_code, 1) << c.output;
  EXPECT_TRUE(has(c, "do not overlap")) << c.output;
}

// fails before issue 18 (commit 63ae30c): CFC 0 and NaN left the channel unfiltered without a word,
// a negative class was used, and "COL:abc" said only "stod".
TEST(BoundedWork, InjuryPeakNeedsAPositiveFilterClass) {
  const fs::path dir = write_curves(test::fresh_temp_dir(), 0.0);
  for (const std::string cfc : {"0", "-60", "nan", "abc", "60x"}) {
    const Cmd c = run_cli("injury " + (dir / "a.csv").string() + " --peak acc:" + cfc);
    EXPECT_EQ(c.exit_code, 1) << cfc << ": " << c.output;
    EXPECT_TRUE(has(c, "--peak acc:" + cfc + ": ")) << c.output;
    EXPECT_TRUE(has(c, "positive")) << c.output;
  }
  const Cmd ok = run_cli("injury " + (dir / "a.csv").string() + " --peak acc:60");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

// fails before issue 18 (commit 63ae30c): head accelerations of 1e300 (a unit mistake) gave HIC
// `value: null` and `pass: false` without a reason.
TEST(BoundedWork, InjuryExplainsAValueThatIsNull) {
  const fs::path dir = test::fresh_temp_dir();
  {
    std::ofstream f(dir / "huge.csv");
    f << "time [s],head.cg.acc.inertial.x [m/s^2],head.cg.acc.inertial.y [m/s^2],head.cg.acc.inertial.z [m/s^2]\n";
    for (int i = 0; i <= 2000; ++i) f << i * 1e-4 << "," << (i > 1000 ? "1e300" : "0") << ",0,0\n";
  }
  const Cmd c = run_cli("injury " + (dir / "huge.csv").string() + " --json " + (dir / "i.json").string());
  std::ifstream in(dir / "i.json");
  ASSERT_TRUE(in) << c.output;
  const auto j = nlohmann::json::parse(in);
  int nulls = 0;
  for (const auto& cr : j["injury"]["criteria"])
    if (cr["value"].is_null()) {
      ++nulls;
      ASSERT_TRUE(cr.contains("error")) << cr.dump();
      const std::string why = cr["error"].get<std::string>();
      EXPECT_NE(why.find("not finite"), std::string::npos) << why;
      EXPECT_NE(why.find("head.cg.acc.inertial.x"), std::string::npos) << why;
      EXPECT_NE(why.find("0.1001"), std::string::npos) << why;  // where the column peaks
    }
  EXPECT_EQ(nulls, 2) << j.dump(2);  // HIC15 and HIC36
  EXPECT_EQ(c.exit_code, 1) << c.output;  // a criterion not computed, as for a too-low rate
}

// fails before issue 18 (commit 63ae30c): Dopri5's blow-up on the stiff floor was reported as a
// singular mass matrix, with the hint for a degenerate inertia.
TEST(BoundedWork, Dopri5BlowUpOnAStiffContactGetsTheContactHint) {
  const fs::path dir = test::fresh_temp_dir();
  const fs::path f = write_scenario(dir, ball_yaml("0.2", "{method: dopri5, max_step: 1.0e-3}", "{rate: 1000}", "1.0e13"));
  const Cmd c = run_cli("run -q " + f.string() + " -o " + (dir / "out").string());
  if (c.exit_code == 0) GTEST_SKIP() << "dopri5 resolved the contact: " << c.output;
  EXPECT_EQ(c.exit_code, 3) << c.output;
  EXPECT_FALSE(has(c, "singular mass matrix")) << c.output;
  EXPECT_TRUE(has(c, "contact stiffness too high for the step")) << c.output;
}

// No data row of a channels.csv holds inf or nan (to_chars writes them so).
void expect_every_row_finite(const fs::path& csv_path) {
  std::ifstream csv(csv_path);
  ASSERT_TRUE(csv) << csv_path;
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    if (line.rfind('#', 0) == 0) continue;
    EXPECT_EQ(line.find("inf"), std::string::npos) << line;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  }
}

// fails before issue 18 (commit 63ae30c): a belt point at 1e308 gave inf/nan belt columns, exit 0
// and complete: true.
TEST(BoundedWork, NonFiniteOutputStopsTheRunNamingTheChannel) {
  const fs::path dir = test::fresh_temp_dir();
  const std::string belt = "belts:\n  - name: lap\n    points:\n      - {vehicle: [1.0e308, 0, 0.03]}\n"
                           "      - {segment: ball, point: [0, 0, 0.05]}\n      - {vehicle: [0, 0.3, 0.03]}\n"
                           "    stiffness: 1.0e4\n";
  const fs::path f = write_scenario(dir, ball_yaml("0.05", "{method: rk4, step: 1.0e-5}", "{rate: 1000}", "1.0e5", belt));
  const Cmd c = run_cli("run -q " + f.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(c.exit_code, 3) << c.output;
  EXPECT_TRUE(has(c, "not finite")) << c.output;
  EXPECT_TRUE(has(c, "belt.lap")) << c.output;
  EXPECT_TRUE(has(c, "t = 0")) << c.output;
  std::ifstream in(dir / "out" / "summary.json");
  ASSERT_TRUE(in);
  EXPECT_EQ(nlohmann::json::parse(in)["complete"], false);
  expect_every_row_finite(dir / "out" / "channels.csv");
}

// A free ball spinning at 1e160 rad/s about its x axis, its joint origin 5 cm off its centre: w and
// the loads are finite (isotropic inertia: no gyroscopic torque), but the centripetal acceleration
// w^2 r is 5e318, beyond double. The run stops at t = 0 naming an acceleration channel, and writes
// no inf (fails before issue 18, commit 63ae30c: the rows held inf and the run completed). Which of
// the two checks catches it (the state's, sim/finite_output.cpp, or the row's, sample_finite) is not
// asserted; FiniteOutput.* in energy_guard_test.cpp tests the row's alone.
TEST(BoundedWork, ChannelOverflowingFromFiniteStateStopsTheRun) {
  const fs::path dir = test::fresh_temp_dir();
  std::ofstream(dir / "spin.yaml") << "duration: 0.01\ngravity: off\noutput: {rate: 1000}\n"
                                      "integrator: {method: rk4, step: 1.0e-4}\n"
                                      "segments:\n  - name: ball\n    parent: vehicle\n"
                                      "    joint: {type: free, name: spin, child_point: [0, 0.05, 0]}\n"
                                      "    mass: 1\n    inertia: [0.001, 0.001, 0.001]\n"
                                      "    initial: {angular_velocity: [1.0e160, 0, 0]}\n";
  const Cmd c = run_cli("run -q " + (dir / "spin.yaml").string() + " -o " + (dir / "out").string() + " --force");
  EXPECT_EQ(c.exit_code, 3) << c.output;
  EXPECT_TRUE(has(c, ".acc")) << c.output;
  EXPECT_TRUE(has(c, "is not finite")) << c.output;
  expect_every_row_finite(dir / "out" / "channels.csv");
}

}  // namespace
}  // namespace occusim
