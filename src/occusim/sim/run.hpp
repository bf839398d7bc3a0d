// The run loop: integrates the model from its initial state and samples the output grid.
// docs/architecture.md decision 7: fixed-step RK4 (the seed's integrator) or adaptive Dormand-Prince 5(4)
// with dense output; either steps exactly to the pulse breakpoints instead of through them.
#pragma once
#include <atomic>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/model/data.hpp"
#include "occusim/model/model.hpp"
#include "occusim/model/state.hpp"

namespace occusim::sim {

struct Options {
  enum class Method { Dopri5, Rk4 } method = Method::Dopri5;
  // Equations of motion: the articulated-body fast path (default) or Kane's (the reference).
  dynamics::Formulation formulation = dynamics::Formulation::ArticulatedBody;
  double duration = 0.2;     // [s]
  double output_rate = 1e3;  // output samples per second [Hz]
  double rtol = 1e-6;        // Dopri5 relative tolerance
  double atol = 1e-8;        // Dopri5 absolute tolerance
  double max_step = 1e-3;    // Dopri5 largest step [s]
  double min_step = 1e-12;   // Dopri5: a smaller step is a numerical failure [s]
  double rk4_step = 1e-5;    // RK4 fixed step [s]
  double settle_damping = 0.0;  // numerical damping rate on every speed, udot -= c u [1/s] (settle.hpp only)
  // Checked after every step: nonzero stops the run with Outcome::Interrupted (the value, e.g. a
  // signal number set by a signal handler, is kept in Result::stop_value). Not owned; may be null.
  const std::atomic<int>* stop = nullptr;
};

// Every outcome but Completed and Interrupted is a numerical failure (CLI exit code 3).
enum class Outcome { Completed, NonFinite, StepTooSmall, TooManySteps, SingularMassMatrix, RunawayEnergy, Interrupted };
const char* to_string(Outcome o);

struct Result {
  Outcome outcome = Outcome::Completed;
  double t_end = 0.0;            // last time reached [s]
  std::string message;           // what went wrong, where, and a hint (empty when completed)
  long steps = 0, rejected = 0, evaluations = 0;
  int stop_value = 0;            // Options::stop's value when Interrupted
  std::vector<std::string> warnings;
  bool completed() const { return outcome == Outcome::Completed; }
};

// The number of output samples of a run: the grid is i / rate, i = 0..N-1, N = floor(duration *
// rate) + 1 (1e-9 slack for rounding). A double, so that a caller can range-check it before it
// becomes an integer (the loader does: scenario/load.cpp).
inline double output_sample_count(double duration, double rate) { return std::floor(duration * rate + 1e-9) + 1.0; }

// Called at each output time with the state and its Data (forward dynamics and accelerations
// evaluated), in time order. An observer whose sample is not finite throws NonFiniteSample before
// keeping it: the run then stops with Outcome::NonFinite naming the channel.
using Observer = std::function<void(const model::State&, const model::Data&)>;
// A channel computed from finite state can still overflow (w x (w x r) at a joint, an angle in
// degrees), so the sampler checks its own row too (issue 18, item 5).
struct NonFiniteSample {
  std::string channel;  // the first channel that is not finite
};
// Called now and then with the time reached.
using Progress = std::function<void(double t)>;

Result run(const model::Model& m, const Options& opt, const Observer& observe, const Progress& progress = {});
// The same from a given initial state (e.g. a settled one, sim/settle.hpp) instead of the model's.
Result run(const model::Model& m, const model::State& initial, const Options& opt, const Observer& observe,
           const Progress& progress = {});

}  // namespace occusim::sim
