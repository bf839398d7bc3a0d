// Settling (issue 3, item 6): the occupant starts in static equilibrium on its seat and restraints
// under gravity, so that the forces at t = 0 are not a drop transient. Before the pulse the vehicle
// moves at constant velocity, so relative to it the occupant moves exactly as in a vehicle at rest:
// the settling run holds the vehicle still, adds a numerical damping -c u to every generalized
// acceleration (it dissipates kinetic energy at rate 2c T, and is absent from the real run), and
// returns the final coordinates and force-element states with the scenario's initial speeds.
//
// Belts are fitted to the settled occupant, as a test engineer buckles and snugs them on the
// seated dummy (docs/belts.md "Fitting after settling"): with fit_belts, the first phase settles
// with every belt unbuckled; then each belt's reference length is set on the settled posture from
// its slack or pretension (setup::fit_elements); if a belt is pretensioned, a second
// phase of the same length settles the occupant against it, and the belts without pretension are
// fitted again on that final posture. Pretensioners never fire while settling.
#pragma once
#include <string>

#include <vector>

#include "occusim/forces/elements.hpp"
#include "occusim/sim/run.hpp"

namespace occusim::sim {

struct SettleOptions {
  double duration = 0.0;  // [s] per phase; 0 = no settling
  double damping = 10.0;  // numerical damping rate c [1/s]: near critical (2 omega) for the slowest mode
  bool fit_belts = true;  // fit the belts to the settled posture (else: to the model's initial posture)
};

struct SettleResult {
  model::Model model;            // the model to run: m, with its belts fitted to the settled posture
  model::State state;            // the settled initial state (t = 0)
  double residual_speed = 0.0;   // largest |u| at the end of settling (rad/s or m/s)
  double pelvis_shift = 0.0;     // how far the root segment's mass centre moved [m]
  int phases = 0;                // settling runs made: 0, 1, or 2 (a pretensioned belt)
  Result run;                    // the last settling run's own result (steps, failure)
  // What could not be fitted on the settled occupant (e.g. a belt its pretensioner would retract
  // completely), each naming its YAML key: an error of the scenario, not a numerical failure. When
  // not empty, settling stopped there and `model` must not be run.
  std::vector<forces::FitProblem> fit_problems;
};

// Settles m from its initial state. Uses opt's integrator settings (not its duration or output).
SettleResult settle(const model::Model& m, const Options& opt, const SettleOptions& s);

}  // namespace occusim::sim
