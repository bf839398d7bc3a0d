// libFuzzer target over what `occusim run` does after loading (docs/reliability.md "Fuzzing"): a
// scenario that loads is cut to its first 20 ms (and 20 ms of settling) and, if its estimated work
// is then small (scenario::estimate_work), settled and run in memory, every output sample computed (sim::sample) and recorded for the injury
// criteria, as `occusim run` does, only without files. Any outcome is fine (complete, numerical
// failure, a belt that does not fit the settled occupant); a crash, a sanitizer report or a hang is a finding. Mutated force
// laws, tables, NaN angles and absurd geometry reach the force elements this way, not only the
// loader. CSV pulse paths resolve against tests/data/scenarios.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "occusim/sim/channels.hpp"
#include "occusim/output/injury_channels.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/scenario/work_estimate.hpp"
#include "occusim/sim/run.hpp"
#include "occusim/sim/settle.hpp"

namespace {

// Far below the command line's limits: a fuzz input must run in well under the 10 s timeout.
constexpr double kFuzzMaxSteps = 5e3;
constexpr double kFuzzMaxValues = 5e5;

// The first 20 ms of the run after at most 20 ms of settling: every force element still acts (the
// occupant starts in contact with its seat and belts), and an input runs in well under the timeout
// even under ASan (the default scenario's whole run took over 10 s there).
constexpr double kFuzzMaxDuration = 0.02;

void run_in_memory(occusim::scenario::Scenario sc) {
  namespace os = occusim;
  sc.run.duration = std::min(sc.run.duration, kFuzzMaxDuration);
  sc.settle.duration = std::min(sc.settle.duration, kFuzzMaxDuration);
  const auto channels = os::sim::channel_list(sc.model, sc.channels);
  const auto w = os::scenario::estimate_work(sc, channels.size());
  if (!os::scenario::work_limit_errors(sc, w).empty()) return;  // `occusim run` refuses these too
  if (w.steps + w.settle_steps > kFuzzMaxSteps || w.values > kFuzzMaxValues) return;
  os::sim::Options opt = sc.run;
  os::sim::SettleResult settled = os::sim::settle(sc.model, opt, sc.settle);
  if (!settled.run.completed() || !settled.fit_problems.empty()) return;  // `occusim run` stops there too
  std::vector<double> row(channels.size());
  os::output::InjuryRecorder injury(channels, os::output::injury_channel_map(sc.model, sc.injury));
  const os::model::Model& fitted = settled.model;
  (void)os::sim::run(fitted, settled.state, opt, [&](const os::model::State& s, const os::model::Data& d) {
    os::sim::sample_finite(fitted, sc.channels, s, d, channels, row);
    injury.record(row);
  });
  (void)injury.evaluate(sc.run.output_rate);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    run_in_memory(occusim::scenario::load_string(text, "fuzz.yaml", OCCUSIM_FUZZ_CSV_DIR));
  } catch (const occusim::scenario::ScenarioError&) {
    // the expected outcome for bad input
  }
  return 0;
}
