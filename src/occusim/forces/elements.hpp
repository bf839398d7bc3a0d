// All force elements of a model, type by type in the order of model/element_types.hpp.
#pragma once
#include <string>
#include <vector>

#include "occusim/model/data.hpp"
#include "occusim/model/model.hpp"
#include "occusim/model/state.hpp"

namespace occusim::forces {

// Clears d.wdot, then applies every element type's loads (apply_<name>, in the list's order).
// Requires kinematics().
void apply_elements(const model::Model& m, const model::State& s, model::Data& d);

// What the elements may give the occupant's motion beyond the energy they took from it (the bound
// of sim/energy_guard.cpp): energy they inject or hold at the start of the run (a pretensioner's
// retraction, a spring stretched at t = 0), and the speed at which a prescribed intrusion moves a
// surface into the occupant.
struct ActiveEnergy {
  double energy = 0.0;           // [J]
  double intrusion_speed = 0.0;  // largest [m/s]
};
// Over every element type, at the start pose in d (kinematics evaluated): energies summed, the
// largest intrusion speed.
ActiveEnergy active_energy(const model::Model& m, const model::Data& d);

// A derived constant that cannot be fitted on a pose (setup/fit_elements.hpp): the YAML key path
// of the input at fault, e.g. "belts[0].pretensioner.length", and what is wrong with it.
struct FitProblem {
  model::ElementKind kind;  // the element's type
  int element = -1;         // its index among the elements of its type
  std::string key;
  std::string message;
};

// Per element type, in forces/<element>.cpp (model/element_types.hpp):
//   apply_<name>          the loads (requires kinematics);
//   active_energy_<name>  the allowance above;
//   fit_<name>            sets its derived constants from the pose in d (kinematics evaluated) and
//                         appends what cannot be fitted (setup::fit_elements calls it).
#define OCCUSIM_DECLARE_FORCES(name, Storage, section, second, hint)                   \
  void apply_##name(const model::Model& m, const model::State& s, model::Data& d); \
  ActiveEnergy active_energy_##name(const model::Model& m, const model::Data& d);  \
  void fit_##name(model::Model& m, const model::Data& d, std::vector<FitProblem>& problems);
OCCUSIM_FORCE_ELEMENTS(OCCUSIM_DECLARE_FORCES)
#undef OCCUSIM_DECLARE_FORCES

}  // namespace occusim::forces
