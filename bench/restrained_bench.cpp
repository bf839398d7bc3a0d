// Speed with every force element (issue 3): the 50th male with joint restraints, seven seat
// springs, a three-point belt, 13 cockpit planes and two contact pairs (bench/restrained_50th.yaml).
// Target: one evaluation within 2x the bare engine's (bench/dynamics_bench.cpp).
#include <benchmark/benchmark.h>

#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"
#include "occusim/sim/settle.hpp"

namespace {

using namespace occusim;

const scenario::Scenario& restrained() {
  static const scenario::Scenario sc = scenario::load_file(OCCUSIM_SOURCE_DIR "/bench/restrained_50th.yaml");
  return sc;
}

sim::Options options(const scenario::Scenario& sc) { return sc.run; }

// The settled occupant (the seat and belt loaded, the belt fitted to it), computed once.
const sim::SettleResult& settled() {
  static const sim::SettleResult s =
      sim::settle(restrained().model, options(restrained()), restrained().settle);
  return s;
}

void BM_ForwardDynamicsABA_Restrained(benchmark::State& st) {
  const model::Model& m = settled().model;
  model::Data d(m);
  const model::State& s = settled().state;
  for (auto _ : st) {
    dynamics::forward_dynamics(m, s, d, dynamics::Formulation::ArticulatedBody);
    benchmark::DoNotOptimize(d.udot.data());
  }
  st.counters["channels"] = static_cast<double>(m.element_channels.size());
}
BENCHMARK(BM_ForwardDynamicsABA_Restrained);

// The 200 ms 20 g sled run from the settled state (Dopri5, no file output).
void BM_Run200ms_Restrained(benchmark::State& st) {
  const model::Model& m = settled().model;
  long steps = 0;
  for (auto _ : st) {
    const sim::Result r = sim::run(m, settled().state, options(restrained()), {});
    steps = r.steps;
    benchmark::DoNotOptimize(r.t_end);
  }
  st.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_Run200ms_Restrained)->Unit(benchmark::kMillisecond);

}  // namespace
