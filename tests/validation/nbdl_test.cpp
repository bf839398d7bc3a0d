// Validation against human volunteers (issue 8, docs/validation.md): the NBDL 15 g frontal
// head-neck scenario, driven by the volunteers' mean T1 motion, against their mean head pitch.
// Data: validation/data/nbdl-15g in the repository (Ewing & Thomas 1972, packaged by ARCGen,
// GPL-3.0: LICENSE-NOTICE.md there). They ship with every clone, so a missing file is a failure,
// never a skip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "occusim/compare/curve.hpp"
#include "occusim/compare/iso18571.hpp"
#include "occusim/sim/channels.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"
#include "../support/small_models.hpp"

namespace fs = std::filesystem;

namespace occusim {
namespace {

const std::string kScenario = std::string(OCCUSIM_SOURCE_DIR) + "/scenarios/nbdl-15g-frontal.yaml";
const fs::path kNbdlDir = fs::path(OCCUSIM_SOURCE_DIR) / "validation" / "data" / "nbdl-15g";
const fs::path kNbdlCsv = kNbdlDir / "nbdl15g_t1_and_head.csv";

struct NbdlRun {
  compare::Curve pitch, accel;  // head.lab.flexion [deg], head.cg.lab.acc.x [m/s^2]
};

// The NBDL run of model m (the scenario's, or a variant of it).
NbdlRun run_nbdl(const scenario::Scenario& sc, const model::Model& m) {
  const auto channels = sim::channel_list(m, sc.channels);
  auto index = [&](const std::string& name) {
    const auto it = std::find_if(channels.begin(), channels.end(), [&](const auto& c) { return c.name == name; });
    EXPECT_NE(it, channels.end()) << name;
    return static_cast<std::size_t>(it - channels.begin());
  };
  const std::size_t ip = index("head.lab.flexion"), ia = index("head.cg.lab.acc.x");
  std::vector<double> row(channels.size());
  NbdlRun out;
  const sim::Result r = sim::run(m, sc.run, [&](const model::State& s, const model::Data& d) {
    sim::sample(m, sc.channels, s, d, row);
    out.pitch.t.push_back(s.t), out.pitch.y.push_back(row[ip]);
    out.accel.t.push_back(s.t), out.accel.y.push_back(row[ia]);
  });
  EXPECT_TRUE(r.completed()) << r.message;
  return out;
}

compare::Curve data(const std::string& column, double scale) {
  compare::Curve c = compare::read_curve(kNbdlCsv.string(), column, "t_ms");
  for (double& t : c.t) t *= 1e-3;
  for (double& y : c.y) y *= scale;
  return c;
}

double iso_overall(const compare::Curve& model, const compare::Curve& test) {
  const double t1 = std::min(model.t.back(), test.t.back()), dt = 1e-4;
  return compare::iso18571(compare::resample_uniform(test, 0.0, t1, dt), compare::resample_uniform(model, 0.0, t1, dt), dt)
      .overall;
}

// Head pitch: the model's peak within the volunteers' mean +- 1 SD at the mean's peak (85.6 deg
// +- 5.8 deg at 166.5 ms in the data), and ISO/TS 18571 overall >= 0.8 ("good"). The tuned scenario
// gives a peak of 86.4 deg and a rating of 0.944 (docs/validation.md); the head x acceleration's
// 0.792 is printed and documented, not asserted.
void expect_volunteers_head_pitch(const NbdlRun& m) {
  const compare::Curve mean = data("Head_YrotDisp_avg", 1.0), sd = data("Head_YrotDisp_sd", 1.0);
  const auto peak = std::max_element(mean.y.begin(), mean.y.end()) - mean.y.begin();
  const double model_peak = *std::max_element(m.pitch.y.begin(), m.pitch.y.end());
  EXPECT_NEAR(model_peak, mean.y[peak], sd.y[peak]) << "data peak " << mean.y[peak] << " deg at " << mean.t[peak]
                                                     << " s, SD " << sd.y[peak];
  const double rating = iso_overall(m.pitch, mean);
  EXPECT_GE(rating, 0.8) << "ISO/TS 18571 overall, head pitch";
  std::printf("NBDL head pitch: peak %.1f deg (data %.1f +- %.1f), ISO/TS 18571 %.3f; head x acc ISO %.3f\n",
              model_peak, mean.y[peak], sd.y[peak], rating, iso_overall(m.accel, data("Head_XAccel_avg", 9.80665)));
}

TEST(Nbdl15g, HeadPitchPeakWithinOneSdAndIsoRatingGood) {
  ASSERT_TRUE(fs::is_regular_file(kNbdlCsv)) << "NBDL data missing: " << kNbdlCsv << " (part of the repository)";
  const scenario::Scenario sc = scenario::load_file(kScenario);
  expect_volunteers_head_pitch(run_nbdl(sc, sc.model));
}

// The built-in occupant's neck flexion defaults (data/occupants/ucin-50th-male.yaml: elastic law,
// damping, range of motion and stops of lower_neck and head_neck) are the ones validated here: put
// into the NBDL head-neck model in place of its own, they meet the same criteria. The two models'
// neck geometry is the same (the built-in's segments), and so is the zero of the angles (neck link
// and head axes parallel to the torso's); a pure rotation about y is the swing-twist flexion, and
// the NBDL model's revolute coordinate. Kept from the NBDL model: each axis's neutral angle (both
// hold the head against gravity in their own start posture: the built-in by `neutral_deg: hold`).
TEST(Nbdl15g, BuiltinOccupantsNeckFlexionMeetsTheSameCriteria) {
  ASSERT_TRUE(fs::is_regular_file(kNbdlCsv)) << "NBDL data missing: " << kNbdlCsv << " (part of the repository)";
  const scenario::Scenario sc = scenario::load_file(kScenario);
  const scenario::Scenario occupant = scenario::load_string("duration: 0.1\noccupant: {builtin: ucin-50th-male}\n", "o.yaml");
  model::Model m = sc.model;
  for (model::JointRestraint& e : m.joint_restraints) {
    const model::JointRestraint* builtin = test::find_restraint(occupant.model, e.name);
    ASSERT_NE(builtin, nullptr) << e.name;
    const double neutral = e.axis[0].neutral;
    e.axis[0] = builtin->axis[0];
    e.axis[0].neutral = neutral;
  }
  expect_volunteers_head_pitch(run_nbdl(sc, m));
}

}  // namespace
}  // namespace occusim
