// Speed of the equations of motion and of a whole run for the default 12-segment occupant.
// Run: make bench (medians of 5 repetitions). Figures are quoted in the README.
#include <benchmark/benchmark.h>

#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"

namespace {

using namespace occusim;

const scenario::Scenario& default_scenario() {
  static const scenario::Scenario sc = scenario::load_file(OCCUSIM_SOURCE_DIR "/bench/bare_50th.yaml");
  return sc;
}

// One evaluation of the equations of motion (kinematics, gravity, Kane's a_pq and f_p, Cholesky).
void BM_ForwardDynamics_Occupant12(benchmark::State& st) {
  const model::Model& m = default_scenario().model;
  model::Data d(m);
  const model::State s = model::initial_state(m);
  for (auto _ : st) {
    dynamics::forward_dynamics(m, s, d);
    benchmark::DoNotOptimize(d.udot.data());
  }
  st.counters["dof"] = m.nv;
}
BENCHMARK(BM_ForwardDynamics_Occupant12);

// The same with the articulated-body algorithm (the fast path, dynamics/aba.hpp).
void BM_ForwardDynamicsABA_Occupant12(benchmark::State& st) {
  const model::Model& m = default_scenario().model;
  model::Data d(m);
  const model::State s = model::initial_state(m);
  for (auto _ : st) {
    dynamics::forward_dynamics(m, s, d, dynamics::Formulation::ArticulatedBody);
    benchmark::DoNotOptimize(d.udot.data());
  }
  st.counters["dof"] = m.nv;
}
BENCHMARK(BM_ForwardDynamicsABA_Occupant12);

// A whole 200 ms run of the bare occupant with Dopri5 (no output written).
void BM_Run200ms_Occupant12(benchmark::State& st) {
  const scenario::Scenario& sc = default_scenario();
  sim::Options o;
  o.duration = 0.2;
  o.output_rate = 10000.0;
  o.rtol = sc.run.rtol;
  o.atol = sc.run.atol;
  o.max_step = sc.run.max_step;
  long steps = 0;
  for (auto _ : st) {
    const sim::Result r = sim::run(sc.model, o, {});
    steps = r.steps;
    benchmark::DoNotOptimize(r.t_end);
  }
  st.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_Run200ms_Occupant12)->Unit(benchmark::kMillisecond);

}  // namespace
