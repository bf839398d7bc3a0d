// Internal to sim/: the model as an ODE system over the flat state vector, and the output grid.
#pragma once
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "occusim/dynamics/forward_dynamics.hpp"
#include "occusim/sim/run.hpp"

namespace occusim::sim {

// Kinetic energy of the segments relative to the vehicle frame: the total and the largest share.
struct EnergyTotals {
  double total = 0.0, largest = 0.0;  // [J]
  int segment = -1;                    // index of the segment with the largest share
};
EnergyTotals relative_kinetic_energy(const model::Model& m, const model::Data& d);

// Runaway-energy check at the output samples (energy_guard.cpp derives the bound).
struct EnergyGuard {
  bool started = false;
  double root_start = 0.0;      // sqrt(T(0) + E_active) [sqrt(J)]
  double half_mass_root = 0.0;  // sqrt(M / 2) [sqrt(kg)]
  double speed = 0.0;           // integral of A dt + 2 v_intrusion [m/s]
  double t_last = 0.0, a_last = 0.0;
  // The force/moment element channel of largest magnitude over the samples so far, for messages:
  // after a blow-up the element that caused it may already be unloaded.
  std::vector<int> force_channels;  // element channels in N or N m (set by System)
  int peak_channel = -1;
  double peak_value = 0.0, peak_time = 0.0;
  void start(const model::Model& m, const model::Data& d, double t);
  // Updates the peak force channel from d (called at every evaluation of the derivative).
  void track_peak(const model::Data& d, double t) {
    for (int c : force_channels) {
      const double v = d.element_out[c];
      if (std::abs(v) > std::abs(peak_value) && std::isfinite(v)) peak_channel = c, peak_value = v, peak_time = t;
    }
  }
  // False (and r set to RunawayEnergy with a message) when the energy exceeds the bound.
  bool check(const model::Model& m, const model::Data& d, double t, Result& r);
};

struct System {
  const model::Model& m;
  model::Data d;
  model::State scratch;   // state unpacked from the flat vector
  bool singular = false;  // a mass matrix was found not positive definite

  dynamics::Formulation formulation;
  double damping;        // numerical damping rate of settling runs [1/s]
  model::State initial;  // where the run starts
  EnergyGuard guard;

  System(const model::Model& model, const model::State& start, const Options& opt)
      : m(model), d(model), scratch(start), formulation(opt.formulation), damping(opt.settle_damping),
        initial(start) {
    // Kane's buffers now, not inside the run's first evaluation: a run's steps allocate nothing.
    if (formulation == dynamics::Formulation::Kane) model::allocate_kane(model, d);
    for (std::size_t i = 0; i < model.element_channels.size(); ++i)
      if (model.element_channels[i].unit == "N" || model.element_channels[i].unit == "N m")
        guard.force_channels.push_back(static_cast<int>(i));
  }

  // ydot = f(t, y); a broken state yields NaN so that the integrator stops with NonFinite.
  void operator()(double t, const VecX& y, VecX& ydot) {
    model::unpack(y, t, scratch);
    if (!dynamics::forward_dynamics(m, scratch, d, formulation)) {
      singular = true;
      ydot.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    dynamics::flat_derivative(m, scratch, d, ydot);
    guard.track_peak(d, t);
    if (damping > 0.0) ydot.segment(13 + m.nq, m.nv) -= damping * scratch.u;
  }
};

// Output grid i / rate, i = 0..N-1 (output_sample_count, run.hpp; range-checked by the loader).
inline long output_count(const Options& o) { return static_cast<long>(output_sample_count(o.duration, o.output_rate)); }
inline double output_time(const Options& o, long i) { return static_cast<double>(i) / o.output_rate; }

// Ends of the integration intervals: the pulse breakpoints inside (0, duration), then duration.
std::vector<double> interval_ends(const model::Model& m, double duration);

// Renormalizes the quaternions of a flat state vector in place.
void project(System& sys, VecX& y);

// Samples one output at (t, y): projects quaternions, evaluates dynamics and accelerations,
// checks for warnings, calls the observer.
// Stops (r.outcome NonFinite / RunawayEnergy) when the sample is broken, one of its output
// channels would not be finite (then the observer is not called), or its energy runs away.
void emit(System& sys, const VecX& y, double t, const Observer& observe, Result& r);
// The name (or name prefix) of the first output channel that would not be finite for the sample in
// d (forward dynamics and joint loads evaluated), or "" when all are (finite_output.cpp).
std::string non_finite_output(const model::Model& m, const model::Data& d);
// True (r set to Interrupted at time t) when Options::stop asks the run to stop.
bool stop_requested(const Options& opt, Result& r, double t);

Result run_dopri5(System& sys, const Options& opt, const Observer& observe, const Progress& progress);
Result run_rk4(System& sys, const Options& opt, const Observer& observe, const Progress& progress);

// Warns (once per joint) when a bryant joint's beta comes within 5 degrees of +-90 degrees.
void check_bryant_singularity(const model::Model& m, const model::State& s, Result& r);
// Warns (once per restraint) when a swing-twist joint restraint swings past forces::kSwingGuard
// (175 deg, 5 deg from its singularity, where its flexion and lateral angles flip: a limb its stops
// did not hold), or a Cardan restraint's lateral angle passes forces::kCardanGuard (85 deg).
// Requires kinematics() in d at time t.
void check_swing_singularity(const model::Model& m, const model::Data& d, double t, Result& r);
// The force or moment element channel (unit N or N m) of largest magnitude in d, or -1 if all are 0.
int largest_force_channel(const model::Model& m, const model::Data& d);
// A message naming the time, the segment and force element at fault and a hint, for a failed run
// (r.message, when already set, is its first part).
std::string diagnose_failure(const model::Model& m, const model::Data& d, const EnergyGuard& guard, const Result& r);

}  // namespace occusim::sim
