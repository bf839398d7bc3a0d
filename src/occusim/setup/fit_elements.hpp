// The setup stage (issue 19; MuJoCo's mj_setConst): every derived constant of the force elements,
// computed once from a pose, above forces/ and dynamics/ and below the loader and settling.
// Today: each belt's geometric length at the pose and its unstretched reference length from its
// slack or pretension (model/belt.hpp, docs/belts.md "Fitting after settling"). The loader fits the
// elements on the initial state; sim::settle fits them again on the settled occupant.
#pragma once
#include <vector>

#include "occusim/forces/elements.hpp"
#include "occusim/model/model.hpp"
#include "occusim/model/state.hpp"

namespace occusim::setup {

// Runs the kinematics of state s, then every element type's fit_<name> (model/element_types.hpp),
// which sets its derived constants in m. Returns what could not be fitted, each naming the YAML key
// at fault ("belts[0].pretensioner.length"); empty: m is ready to run from s.
std::vector<forces::FitProblem> fit_elements(model::Model& m, const model::State& s);
// The same on the model's initial state.
std::vector<forces::FitProblem> fit_elements(model::Model& m);

}  // namespace occusim::setup
