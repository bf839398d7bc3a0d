// Soak (issue 7, item 7; docs/reliability.md "Soak"): a few hundred randomly perturbed versions of
// the default scenario (belted occupant on the seat) run for a short time. Each must either complete
// with finite outputs, or stop with a documented numerical-failure outcome whose message names the
// time and gives a hint -- never throw, crash or hang (ctest's timeout catches a hang).
//
// Ranges (fixed seed, uniform): pulse peak 5..40 g at 10..30 ms, back to 0 at twice that;
// posture of torso, neck, head and upper arms +-8 deg (pitch) about the built-in posture; every seat
// spring's stiffness and damping x0.5..2, friction 0..0.8; belt stiffness x0.5..2; integrator
// dopri5 (7 in 8) or rk4 with step 2e-5 s; 40 ms simulated, no settling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "occusim/sim/channels.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"

namespace occusim {
namespace {

#ifdef OCCUSIM_NO_ALLOC_COUNTER
constexpr int kRuns = 20;  // sanitizer builds run ~10x slower: fewer samples, same ranges
#else
constexpr int kRuns = 200;
#endif

const std::string kDefault = std::string(OCCUSIM_SOURCE_DIR) + "/scenarios/default.yaml";

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// The default scenario with one random perturbation per parameter (ranges in the header).
std::string perturbed_scenario(std::mt19937& rng) {
  YAML::Node doc = YAML::LoadFile(kDefault);
  doc.remove("settle");
  doc["duration"] = 0.04;
  doc["output"]["rate"] = 1000;
  const double peak_g = uniform(rng, 5.0, 40.0), t_peak = uniform(rng, 10.0, 30.0);
  YAML::Node x = doc["vehicle"]["pulse"]["x"];
  x["points"] = YAML::Load("[[0, 0], [" + std::to_string(t_peak) + ", " + std::to_string(-peak_g) + "], [" +
                           std::to_string(2 * t_peak) + ", 0]]");
  const std::pair<const char*, double> pitch[] = {{"upper_torso", 4.0}, {"neck", -12.0}, {"head", -10.0},
                                                  {"upper_arm_left", 10.0}, {"upper_arm_right", 10.0}};
  for (const auto& [segment, base] : pitch)
    doc["occupant"]["posture"][segment] = YAML::Load("[0, " + std::to_string(base + uniform(rng, -8.0, 8.0)) + ", 0]");
  // the built-in seat written out, so that its springs can be perturbed
  YAML::Node seat = YAML::LoadFile(OCCUSIM_SOURCE_DIR "/data/seats/ucin-50th-male.yaml");
  seat.remove("name");
  seat.remove("description");
  doc["seat"] = seat;
  for (YAML::Node spring : doc["seat"]["springs"]) {
    spring["law"]["stiffness"] = spring["law"]["stiffness"].as<double>() * uniform(rng, 0.5, 2.0);
    spring["law"]["damping"] = spring["law"]["damping"].as<double>() * uniform(rng, 0.5, 2.0);
    spring["friction"] = uniform(rng, 0.0, 0.8);
  }
  for (YAML::Node belt : doc["belts"]) belt["stiffness"] = belt["stiffness"].as<double>() * uniform(rng, 0.5, 2.0);
  if (std::uniform_int_distribution<int>(0, 7)(rng) == 0)
    doc["integrator"] = YAML::Load("{method: rk4, step: 2.0e-5}");
  std::ostringstream out;
  out << doc;
  return out.str();
}

TEST(Soak, PerturbedScenariosCompleteFiniteOrFailAsDocumented) {
  std::mt19937 rng(20261214);
  int completed = 0, failed = 0;
  for (int i = 0; i < kRuns; ++i) {
    const std::string yaml = perturbed_scenario(rng);
    SCOPED_TRACE("run " + std::to_string(i) + ":\n" + yaml);
    scenario::Scenario sc;
    ASSERT_NO_THROW(sc = scenario::load_string(yaml, "soak.yaml", OCCUSIM_SOURCE_DIR "/scenarios"));
    std::vector<double> row(sim::channel_list(sc.model, sc.channels).size());
    bool finite = true;
    long rows = 0;
    const sim::Result r = sim::run(sc.model, sc.run, [&](const model::State& s, const model::Data& d) {
      sim::sample(sc.model, sc.channels, s, d, row);
      for (double v : row) finite = finite && std::isfinite(v);
      ++rows;
    });
    EXPECT_TRUE(finite) << "a sample with a non-finite value was passed to the output";
    if (r.completed()) {
      ++completed;
      EXPECT_EQ(rows, 41);
      continue;
    }
    ++failed;
    EXPECT_NE(r.outcome, sim::Outcome::Interrupted);
    EXPECT_NE(r.message.find("t = "), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("hint:"), std::string::npos) << r.message;
    EXPECT_LT(r.t_end, sc.run.duration);
  }
  std::cout << "soak: " << completed << " completed, " << failed << " stopped with a numerical failure\n";
  EXPECT_GT(completed, kRuns / 2);  // the ranges are physical: most runs must complete
}

}  // namespace
}  // namespace occusim
