// Adaptive run: Dormand-Prince 5(4), restarted at every pulse breakpoint, output by dense output.
#include "occusim/integrate/dopri5.hpp"
#include "occusim/sim/system.hpp"

namespace occusim::sim {

namespace {
// Whether the mass matrix is regular at the last accepted state: then a singular one met during the
// step was at a trial state thrown far off by a blow-up (a stiff contact's force of 1e20 N), not
// a property of the model, and the failure is the blow-up's (issue 18, item 14; RK4 sees the
// same blow-up as a non-finite state). Allocates a Data, once, after the failure.
bool regular_at_accepted(const System& sys, double t, const VecX& y_accepted) {
  model::State s = sys.initial;
  model::unpack(y_accepted, t, s);
  model::normalize_quaternions(sys.m, s);
  model::Data d(sys.m);
  return dynamics::forward_dynamics(sys.m, s, d, sys.formulation);
}

Outcome failure(const System& sys, integrate::StepStatus st, double t, const VecX& y_accepted) {
  if (sys.singular && !regular_at_accepted(sys, t, y_accepted)) return Outcome::SingularMassMatrix;
  if (sys.singular) return Outcome::NonFinite;
  switch (st) {
    case integrate::StepStatus::NonFinite: return Outcome::NonFinite;
    case integrate::StepStatus::TooManySteps: return Outcome::TooManySteps;
    default: return Outcome::StepTooSmall;
  }
}
}  // namespace

Result run_dopri5(System& sys, const Options& opt, const Observer& observe, const Progress& progress) {
  Result r;
  integrate::Dopri5Options o;
  o.rtol = opt.rtol;
  o.atol = opt.atol;
  o.h_max = opt.max_step;
  o.h_min = opt.min_step;
  const int n = model::flat_size(sys.m);
  integrate::Dopri5 stepper(n, o);
  VecX y(n), y_out(n);
  model::pack(sys.initial, y);
  const long n_out = output_count(opt);
  long next_out = 0;
  double t0 = 0.0;
  bool stopped_at_sample = false;  // emit() ended the run: its time is the sample's, not the step's
  for (double t_end : interval_ends(sys.m, opt.duration)) {
    stepper.reset(sys, t0, y);  // a breakpoint is a kink in the forcing: restart there
    while (r.completed() && stepper.t() < t_end) {
      const integrate::StepStatus st = stepper.step(sys, t_end);
      if (st != integrate::StepStatus::Accepted) {
        r.outcome = failure(sys, st, stepper.t(), stepper.y());
        break;
      }
      // The projection moves y by O(tolerance); the FSAL derivative is kept (see dopri5.hpp).
      project(sys, stepper.y_mutable());
      // A step spans several output times: no sample after the one that ended the run is emitted.
      for (; r.completed() && next_out < n_out && output_time(opt, next_out) <= stepper.t() * (1.0 + 1e-12);
           ++next_out) {
        const double t = output_time(opt, next_out);
        stepper.dense(t, y_out);
        emit(sys, y_out, t, observe, r);
        stopped_at_sample = !r.completed();
      }
      if (progress) progress(stepper.t());
      if (r.completed()) stop_requested(opt, r, stepper.t());
    }
    if (!stopped_at_sample) r.t_end = stepper.t();
    if (!r.completed()) break;
    y = stepper.y();
    t0 = t_end;
  }
  r.steps = stepper.n_steps();
  r.rejected = stepper.n_rejected();
  r.evaluations = stepper.n_evals();
  return r;
}

}  // namespace occusim::sim
