// Tests of scenario/: YAML -> Model mapping (hand-computed numbers) and the error diagnostics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <string>

#include "../support/scenario_errors.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/scenario/yaml_reader.hpp"
#include "occusim/math/units.hpp"

namespace occusim::model {
const std::map<std::string, std::string>& embedded_occupants();
}

namespace occusim::scenario {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(OCCUSIM_SOURCE_DIR) / "tests" / "data";
using units::kStandardGravity;
constexpr double kTol = 1e-12;

// A minimal valid body list, appended to inline scenarios.
const char* kOneBox = R"(
segments:
  - {name: box, parent: vehicle, joint: {type: free}, mass: 1, inertia: [0.01, 0.01, 0.01]}
)";

void expect_vec(const Eigen::VectorXd& actual, std::initializer_list<double> expected) {
  ASSERT_EQ(actual.size(), static_cast<Eigen::Index>(expected.size()));
  Eigen::Index i = 0;
  for (double e : expected) EXPECT_NEAR(actual[i++], e, kTol) << "component " << i - 1;
}

using test::errors_of;

TEST(Scenario, TwoSegmentsMapGeometryInertiaAndInitialState) {
  const Scenario sc = load_file((kData / "scenarios" / "two_segments.yaml").string());
  const model::Model& m = sc.model;
  EXPECT_EQ(m.title, "Two bodies");
  EXPECT_DOUBLE_EQ(sc.run.duration, 0.1);
  EXPECT_EQ(sc.run.method, sim::Options::Method::Rk4);
  expect_vec(m.gravity_I, {0, 0, 9.81});
  ASSERT_EQ(m.segments.size(), 2u);
  EXPECT_EQ(m.nq, 7 + 4);
  EXPECT_EQ(m.nv, 6 + 3);

  const model::Segment& pelvis = m.segments[0];
  EXPECT_EQ(pelvis.parent, -1);
  EXPECT_EQ(pelvis.joint, model::JointType::Free);
  EXPECT_EQ(pelvis.joint_name, "pelvis_joint");
  expect_vec(pelvis.xi, {0.1, 0.0, -0.3});     // xi = parent_point on the vehicle
  expect_vec(pelvis.r, {-0.02, 0.0, -0.05});   // r = -child_point
  EXPECT_DOUBLE_EQ(pelvis.mass, 10.0);
  EXPECT_TRUE(pelvis.inertia_G.isApprox(Eigen::Vector3d(0.1, 0.08, 0.09).asDiagonal().toDenseMatrix()));
  EXPECT_EQ(pelvis.shape.kind, model::Shape::Kind::Ellipsoid);
  expect_vec(pelvis.shape.semi_axes, {0.1, 0.15, 0.1});
  // q = [displacement, quaternion of Ry(90 deg)] = [.., cos 45, 0, sin 45, 0]; u = [v, w].
  const double h = std::sqrt(0.5);
  expect_vec(pelvis.q0, {0.01, 0.02, 0.03, h, 0, h, 0});
  expect_vec(pelvis.u0, {1, 2, 3, 0.1, 0.2, 0.3});

  const model::Segment& torso = m.segments[1];
  EXPECT_EQ(torso.parent, 0);
  EXPECT_EQ(torso.joint, model::JointType::Ball);
  EXPECT_EQ(torso.joint_name, "lumbar");
  // xi = r_parent + parent_point = (-0.02, 0, -0.05) + (0, 0, -0.15).
  expect_vec(torso.xi, {-0.02, 0.0, -0.2});
  expect_vec(torso.r, {0.0, 0.0, -0.2});
  Mat3 I;
  I << 0.5, 0.01, 0, 0.01, 0.4, 0, 0, 0, 0.3;
  EXPECT_TRUE(torso.inertia_G.isApprox(I));
  EXPECT_EQ(torso.shape.kind, model::Shape::Kind::EllipticCylinder);
  EXPECT_DOUBLE_EQ(torso.shape.length, 0.4);
  EXPECT_DOUBLE_EQ(torso.shape.ax_top, 0.12);
  EXPECT_DOUBLE_EQ(torso.shape.ay_bottom, 0.16);
  expect_vec(torso.q0, {h, 0, 0, h});  // Rz(90 deg)
  expect_vec(torso.u0, {1, 0, 0});
}

TEST(Scenario, PulseInGAndMillisecondsConvertsToSI) {
  const Scenario sc = load_string(std::string(R"(
duration: 0.1
vehicle:
  initial_velocity: [13.4, 0, 0]
  initial_angular_velocity: [0, 0.5, 0]
  pulse:
    time_unit: ms
    x: {unit: g, points: [[0, 0], [40, -20], [80, 0]]}
    ry: {unit: deg/s^2, points: [[0, 0], [10, 180]]}
)") + kOneBox, "pulse.yaml");
  const model::VehiclePulse& v = sc.model.vehicle;
  expect_vec(v.v0, {13.4, 0, 0});
  expect_vec(v.w0, {0, 0.5, 0});
  ASSERT_EQ(v.linear[0].x.size(), 3u);
  EXPECT_NEAR(v.linear[0].x[1], 0.040, kTol);
  EXPECT_NEAR(v.linear[0].x[2], 0.080, kTol);
  EXPECT_NEAR(v.linear[0].y[1], -20.0 * kStandardGravity, kTol);
  EXPECT_TRUE(v.linear[1].empty());
  EXPECT_TRUE(v.angular[0].empty());
  ASSERT_EQ(v.angular[1].y.size(), 2u);
  EXPECT_NEAR(v.angular[1].x[1], 0.010, kTol);
  EXPECT_NEAR(v.angular[1].y[1], std::numbers::pi, kTol);
  const auto& bp = sc.model.breakpoints;
  EXPECT_TRUE(std::find_if(bp.begin(), bp.end(), [](double t) { return std::abs(t - 0.04) < kTol; }) !=
              bp.end());
}

TEST(Scenario, CsvPulseLoadsRelativeToTheScenarioFile) {
  const Scenario sc = load_file((kData / "scenarios" / "csv_pulse.yaml").string());
  const model::VehiclePulse& v = sc.model.vehicle;
  ASSERT_EQ(v.linear[0].x.size(), 3u);
  EXPECT_NEAR(v.linear[0].x[1], 0.01, kTol);
  EXPECT_NEAR(v.linear[0].y[1], -10.0 * kStandardGravity, 1e-9);
  ASSERT_EQ(v.linear[2].y.size(), 3u);  // default time column: the first
  EXPECT_NEAR(v.linear[2].y[1], 1.5, kTol);
  EXPECT_TRUE(v.linear[1].empty());
}

TEST(Scenario, BuiltinOccupantWithPositionPostureAndExtraBody) {
  if (!model::embedded_occupants().count("ucin-50th-male")) GTEST_SKIP() << "ucin-50th-male not built in";
  const Scenario sc = load_file((kData / "scenarios" / "sled_50th.yaml").string());
  const model::Model& m = sc.model;
  const int pelvis = m.find_segment("pelvis"), thigh = m.find_segment("thigh_left");
  const int bag = m.find_segment("bag");
  ASSERT_GE(pelvis, 0);
  ASSERT_GE(thigh, 0);
  ASSERT_EQ(bag, static_cast<int>(m.segments.size()) - 1);  // custom segments are appended
  expect_vec(m.segments[pelvis].xi, {0.2, 0.0, -0.3});        // occupant.position
  const model::Segment& t = m.segments[thigh];
  ASSERT_EQ(t.joint, model::JointType::Ball);
  const double a = 85.0 * std::numbers::pi / 360.0;  // half of 85 deg: quaternion of Ry(85 deg)
  expect_vec(t.q0, {std::cos(a), 0, std::sin(a), 0});
  const model::Segment& b = m.segments[bag];
  EXPECT_EQ(b.parent, pelvis);
  EXPECT_EQ(b.joint, model::JointType::Fixed);
  EXPECT_EQ(b.nq, 0);
  expect_vec(b.xi, {m.segments[pelvis].r.x() + 0.1, m.segments[pelvis].r.y(), m.segments[pelvis].r.z()});
}

TEST(Scenario, DefaultsAndGravityOff) {
  const Scenario sc = load_string(std::string("duration: 0.5\ngravity: off\n") + kOneBox, "d.yaml");
  expect_vec(sc.model.gravity_I, {0, 0, 0});
  EXPECT_EQ(sc.run.method, sim::Options::Method::Dopri5);
  EXPECT_DOUBLE_EQ(sc.run.rtol, 1e-6);
  EXPECT_DOUBLE_EQ(sc.run.output_rate, 10000.0);  // 10 kHz: enough for CFC 1000 (docs/injury.md)
  EXPECT_EQ(sc.file, "d.yaml");
  const model::Segment& s = sc.model.segments[0];
  EXPECT_EQ(s.joint_name, "box_joint");
  expect_vec(s.q0, {0, 0, 0, 1, 0, 0, 0});
  const Scenario g = load_string(std::string("duration: 0.5\n") + kOneBox, "d.yaml");
  expect_vec(g.model.gravity_I, {0, 0, kStandardGravity});
}

TEST(Scenario, JointTypesGetTheirCoordinates) {
  const Scenario sc = load_string(R"(
duration: 0.1
segments:
  - {name: a, parent: vehicle, joint: {type: bryant}, mass: 1, inertia: [1, 1, 1],
     initial: {angles_deg: [90, 0, 0], angular_velocity: [1, 2, 3]}}
  - {name: b, parent: a, joint: {type: revolute, axis: [0, 0, 2]}, mass: 1, inertia: [1, 1, 1],
     initial: {angle_deg: 180, angular_velocity: 4}}
  - {name: c, parent: b, joint: {type: universal, axis: [1, 0, 0], axis2: [0, 1, 0]}, mass: 1,
     inertia: [1, 1, 1], initial: {angles_deg: [90, -90], angular_velocity: [5, 6]}}
)", "j.yaml");
  const auto& s = sc.model.segments;
  const double pi = std::numbers::pi;
  expect_vec(s[0].q0, {pi / 2, 0, 0});
  expect_vec(s[0].u0, {1, 2, 3});
  expect_vec(s[1].axis1, {0, 0, 1});
  expect_vec(s[1].q0, {pi});
  expect_vec(s[1].u0, {4});
  expect_vec(s[2].q0, {pi / 2, -pi / 2});
  expect_vec(s[2].u0, {5, 6});
}

// ---- errors --------------------------------------------------------------------------------------

struct Expectation {
  int line = 0;
  std::string path, message;
};

// Every leading "# expect: LINE: key.path: message substring" line of a bad file.
std::vector<Expectation> expectations(const fs::path& file) {
  std::ifstream in(file);
  std::vector<Expectation> out;
  const std::regex re(R"(^# expect: (\d+): ([^ ]*): (.+)$)");
  std::smatch m;
  for (std::string line; std::getline(in, line) && line.starts_with("# expect:");)
    if (std::regex_match(line, m, re)) out.push_back({std::stoi(m[1]), m[2], m[3]});
  return out;
}

std::string dump(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += "  " + d.str() + "\n";
  return s;
}

TEST(ScenarioErrors, EachBadFileReportsItsMistake) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kData / "bad"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 18u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const auto expected = expectations(file);
    ASSERT_FALSE(expected.empty()) << "no `# expect:` line";
    std::vector<Diagnostic> ds;
    try {
      load_file(file.string());
      ADD_FAILURE() << "loaded without error";
      continue;
    } catch (const ScenarioError& e) {
      ds = e.diagnostics;
    }
    for (const Expectation& x : expected) {
      const bool found = std::any_of(ds.begin(), ds.end(), [&](const Diagnostic& d) {
        return d.line == x.line && d.path == x.path && d.message.find(x.message) != std::string::npos &&
               d.file == file.string();
      });
      EXPECT_TRUE(found) << "expected " << x.line << ": " << x.path << ": " << x.message << "\ngot:\n"
                         << dump(ds);
    }
  }
}

TEST(ScenarioErrors, CollectsEveryMistakeOfAFile) {
  const auto ds = errors_of(R"(
duration: -1
integrator: {method: euler}
segments:
  - {name: a, parent: vehicle, joint: {type: free}, mass: 0, inertia: [1, 1, 1]}
  - {name: b, parent: c, joint: {type: ball}, mass: 1, inertia: [1, 1, 5]}
)");
  std::vector<std::string> paths;
  for (const auto& d : ds) paths.push_back(d.path);
  const std::vector<std::string> expected = {"duration", "integrator.method", "segments[0].mass",
                                             "segments[1].parent", "segments[1].inertia"};
  EXPECT_EQ(paths, expected) << dump(ds);
}

TEST(ScenarioErrors, MessageFormatNamesFileLineColumnAndPath) {
  const auto ds = errors_of(std::string("duration: 0.1\nvehicle:\n  pulse:\n    Rx: {unit: g}\n") + kOneBox);
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].str(), "inline.yaml:4:5: vehicle.pulse.Rx: unknown key \"Rx\"; did you mean `rx`?");
  try {
    load_string("duration: x\ntitle: [1]\n" + std::string(kOneBox), "two.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(),
                 "two.yaml:1:11: duration: expected a number, found \"x\"\n"
                 "two.yaml:2:8: title: expected a string, found a list of 1 item");
  }
}

TEST(ScenarioErrors, YamlSyntaxErrorGivesTheParserLine) {
  const auto ds = errors_of("duration: 0.1\nsegments:\n  - {name: a, mass: [1, 2\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].file, "inline.yaml");
  EXPECT_GE(ds[0].line, 3);
  EXPECT_NE(ds[0].message.find("YAML syntax error"), std::string::npos);
}

TEST(ScenarioErrors, UnreadableAndEmptyFiles) {
  try {
    load_file((kData / "no_such_scenario.yaml").string());
    FAIL();
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.diagnostics.size(), 1u);
    EXPECT_NE(e.diagnostics[0].message.find("cannot read the scenario file"), std::string::npos);
  }
  const auto ds = errors_of("# nothing here\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_NE(ds[0].message.find("empty"), std::string::npos);
}

TEST(ScenarioErrors, SuggestionsUseDamerauLevenshteinDistance) {
  EXPECT_EQ(edit_distance("duration", "duration"), 0);
  EXPECT_EQ(edit_distance("duraiton", "duration"), 1);  // transposition
  EXPECT_EQ(edit_distance("mas", "mass"), 1);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  const std::vector<std::string> keys = {"x", "y", "z", "rx", "ry", "rz", "time_unit"};
  EXPECT_EQ(suggest("RX", keys), "rx");          // case variant
  EXPECT_EQ(suggest("timeunit", keys), "time_unit");
  EXPECT_EQ(suggest("q", keys), std::nullopt);   // a one-letter rewrite is no suggestion
  EXPECT_EQ(suggest("velocity", keys), std::nullopt);
}

// ---- issue 18: robustness of the loader -----------------------------------------------------------

// Item 14: normalising [1e308, 1e308, 0] overflowed (norm = inf, so the axis became zero and the
// model failed at `segments`, not at the axis). With a scaled norm it is the direction (1, 1, 0).
// Fails before issue 18 (commit 63ae30c).
TEST(ScenarioIssue18, HugeDirectionComponentsAreNormalisedWithoutOverflow) {
  const Scenario sc = load_string(R"(
duration: 0.1
segments:
  - {name: a, parent: vehicle, joint: {type: free}, mass: 1, inertia: [1, 1, 1],
     shape: {type: ellipsoid, semi_axes: [0.1, 0.1, 0.1]}}
  - {name: b, parent: a, joint: {type: revolute, axis: [1e308, 1e308, 0]}, mass: 1, inertia: [1, 1, 1]}
planes:
  - {name: floor, point: [0, 0, 0.5], normal: [0, -1e308, -1e308], law: {stiffness: 1e5}}
)", "axis.yaml");
  const double h = std::sqrt(0.5);
  expect_vec(sc.model.segments[1].axis1, {h, h, 0});
  ASSERT_EQ(sc.model.contacts.planes.size(), 1u);
  expect_vec(sc.model.contacts.planes[0].normal_V, {0, -h, -h});
}

// n boxes named s0 .. s(n-1) on the vehicle, each `extra` appended to the item's map.
std::string boxes(int n, const std::string& extra = "") {
  std::string s = "segments:\n";
  for (int i = 0; i < n; ++i)
    s += "  - {name: s" + std::to_string(i) + ", parent: vehicle, joint: {type: free}, mass: 1, inertia: [1, 1, 1]" +
         extra + "}\n";
  return s;
}

// Item 10: a list of names in a message ("expected one of: ...") shows at most the 5 closest and
// says how many more there are. Fails before issue 18 (commit 63ae30c): all 40 were listed.
TEST(ScenarioIssue18, NameListsInMessagesShowAtMostFiveNames) {
  const auto ds = errors_of("duration: 0.1\n" + boxes(40) + "injury: {head: s3x}\noutput: {lab_channels: [q]}\n");
  ASSERT_EQ(ds.size(), 2u) << dump(ds);
  for (const Diagnostic& d : ds) {
    SCOPED_TRACE(d.str());
    const std::string list = d.message.substr(d.message.find("expected one of: "));
    EXPECT_EQ(std::count(list.begin(), list.end(), ','), 4) << list;
    EXPECT_NE(list.find("(and 35 more)"), std::string::npos);
  }
  EXPECT_NE(ds[0].message.find("did you mean \"s3\"?"), std::string::npos);
  EXPECT_NE(ds[0].message.find("expected one of: s3, "), std::string::npos);  // the closest first
}

// Item 10: the diagnostics are capped; the last one says how many were left out. Fails before
// issue 18 (commit 63ae30c): 120 diagnostics.
TEST(ScenarioIssue18, DiagnosticsAreCappedWithAndNMore) {
  const auto ds = errors_of("duration: 0.1\n" + boxes(120, ", colour: red"));
  ASSERT_EQ(ds.size(), kMaxDiagnostics + 1) << dump(ds);
  EXPECT_EQ(ds[0].line, 3);
  EXPECT_EQ(ds[kMaxDiagnostics - 1].path, "segments[" + std::to_string(kMaxDiagnostics - 1) + "].colour");
  EXPECT_EQ(ds.back().str(), "inline.yaml: and " + std::to_string(120 - kMaxDiagnostics) +
                                 " more errors (only the first " + std::to_string(kMaxDiagnostics) + " are shown)");
}

// Item 10: a suggestion is looked for only among names within 2 characters of the word's length
// (farther ones are more than 2 edits away), and not at all for a word longer than 200 characters:
// the edit distance costs the product of the lengths (a 1 MB key against a 1 MB name: 10^12).
// Fails before issue 18 (commit 63ae30c): the long word got a suggestion.
TEST(ScenarioIssue18, SuggestionsSkipHugeWords) {
  const std::vector<std::string> names = {"pelvis", std::string(5000, 'a'), std::string(201, 'b')};
  EXPECT_EQ(suggest("pelvs", names), "pelvis");
  EXPECT_EQ(suggest(std::string(5001, 'a'), names), std::nullopt);
  EXPECT_EQ(suggest(std::string(200, 'b'), names), std::nullopt);
}

std::vector<std::string> paths_of(const std::vector<Diagnostic>& ds) {
  std::vector<std::string> out;
  for (const auto& d : ds) out.push_back(d.path);
  return out;
}

const char* kSectionsWithOneMistakeEach = R"(
joint_restraints:
  - {joint: neck, flexion: {stiffness: -5}}
belts:
  - {name: b, points: [{vehicle: [-0.3, 0, -0.5]}, {segment: torso, point: [0.1, 0, 0]}], stiffness: -1}
planes:
  - {name: dash, point: [0.7, 0, -0.3], normal: [-1, 0, 0], law: {stiffness: -2e5}}
injury: {chest: torso, femur: x}
plots:
  - {name: p, y: [torso.cg.pos.veh.q]}
)";

// Item 13: a section whose prerequisites (the segments) failed is still read for its own errors,
// without follow-on errors about the segments. Fails before issue 18 (commit 63ae30c): only the
// segment's errors were reported.
TEST(ScenarioIssue18, SectionsAreReadAfterASegmentFailed) {
  const auto ds = errors_of(std::string(R"(
duration: 0.1
segments:
  - {name: torso, parent: vehicle, joint: {type: free}, mass: -30, inertia: [1, 1, 1]}
  - {name: head, parent: torso, joint: {type: ball, name: neck}, mass: 4, inertia: [1, 1, 9]}
)") + kSectionsWithOneMistakeEach);
  const std::vector<std::string> expected = {
      "segments[0].mass", "segments[1].inertia", "joint_restraints[0].flexion.stiffness",
      "belts[0].stiffness", "planes[0].law.stiffness", "injury.femur", "plots[0].y[0]"};
  EXPECT_EQ(paths_of(ds), expected) << dump(ds);
}

// Item 13: when the body list itself is incomplete (an unknown built-in occupant), references to
// its segments cannot be checked, but every other mistake of the sections is still reported.
// Fails before issue 18 (commit 63ae30c): only the occupant's error was reported.
TEST(ScenarioIssue18, SectionsAreReadAfterTheBuiltinOccupantFailed) {
  if (!model::embedded_occupants().count("ucin-50th-male")) GTEST_SKIP() << "ucin-50th-male not built in";
  const auto ds = errors_of(std::string("duration: 0.1\noccupant: {builtin: ucin-50th-mal}\n") +
                            kSectionsWithOneMistakeEach);
  const std::vector<std::string> expected = {"occupant.builtin", "belts[0].stiffness",
                                             "planes[0].law.stiffness", "injury.femur"};
  EXPECT_EQ(paths_of(ds), expected) << dump(ds);
}

}  // namespace
}  // namespace occusim::scenario
