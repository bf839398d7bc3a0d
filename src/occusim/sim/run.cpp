#include "occusim/sim/run.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

#include "occusim/dynamics/joint_loads.hpp"
#include "occusim/sim/system.hpp"

namespace occusim::sim {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::Completed: return "completed";
    case Outcome::NonFinite: return "non-finite state";
    case Outcome::StepTooSmall: return "step size underflow";
    case Outcome::TooManySteps: return "step limit reached";
    case Outcome::SingularMassMatrix: return "singular mass matrix";
    case Outcome::RunawayEnergy: return "runaway energy";
    case Outcome::Interrupted: return "interrupted";
  }
  return "?";
}

std::vector<double> interval_ends(const model::Model& m, double duration) {
  std::vector<double> ends;
  for (double b : m.breakpoints)
    if (b > 0.0 && b < duration * (1.0 - 1e-12)) ends.push_back(b);
  ends.push_back(duration);
  return ends;
}

void project(System& sys, VecX& y) {
  model::unpack(y, sys.scratch.t, sys.scratch);
  model::normalize_quaternions(sys.m, sys.scratch);
  model::pack(sys.scratch, y);
}

// diagnose_failure() adds the segment, the element at fault and a hint to the message.
void stop_non_finite(const std::string& channel, double t, Result& r) {
  r.outcome = Outcome::NonFinite;
  r.t_end = t;
  std::ostringstream msg;
  msg << "numerical failure at t = " << t << " s: output channel " << channel << " is not finite";
  r.message = msg.str();
}

void emit(System& sys, const VecX& y, double t, const Observer& observe, Result& r) {
  model::unpack(y, t, sys.scratch);
  model::normalize_quaternions(sys.m, sys.scratch);
  if (!dynamics::forward_dynamics(sys.m, sys.scratch, sys.d, sys.formulation)) {
    r.outcome = Outcome::SingularMassMatrix;
    r.t_end = t;
    return;
  }
  dynamics::joint_loads(sys.m, sys.scratch, sys.d);  // accelerations and transmitted joint loads
  check_bryant_singularity(sys.m, sys.scratch, r);
  check_swing_singularity(sys.m, sys.d, t, r);
  if (const std::string channel = non_finite_output(sys.m, sys.d); !channel.empty())
    return stop_non_finite(channel, t, r);  // the sample is not written: every row written is finite
  if (!sys.d.udot.allFinite()) {
    r.outcome = Outcome::NonFinite;
    r.t_end = t;
    return;
  }
  if (observe) {
    try {
      observe(sys.scratch, sys.d);
    } catch (const NonFiniteSample& e) {
      return stop_non_finite(e.channel, t, r);  // the observer kept nothing of this sample
    }
  }
  sys.guard.check(sys.m, sys.d, t, r);  // after the observer: the sample that shows the runaway is kept
}

bool stop_requested(const Options& opt, Result& r, double t) {
  if (!opt.stop) return false;
  const int v = opt.stop->load(std::memory_order_relaxed);
  if (v == 0) return false;
  r.outcome = Outcome::Interrupted;
  r.stop_value = v;
  r.t_end = t;
  return true;
}

Result run(const model::Model& m, const Options& opt, const Observer& observe, const Progress& progress) {
  return run(m, model::initial_state(m), opt, observe, progress);
}

Result run(const model::Model& m, const model::State& initial, const Options& opt, const Observer& observe,
           const Progress& progress) {
  if (!(opt.duration > 0.0) || !(opt.output_rate > 0.0))
    throw std::invalid_argument("run: duration and output rate must be positive");
  System sys(m, initial, opt);
  Result r = opt.method == Options::Method::Rk4 ? run_rk4(sys, opt, observe, progress)
                                                : run_dopri5(sys, opt, observe, progress);
  if (!r.completed()) r.message = diagnose_failure(m, sys.d, sys.guard, r);
  return r;
}

}  // namespace occusim::sim
