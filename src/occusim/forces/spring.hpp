// Loads of the springs (see model/spring.hpp for the model and docs/springs.md for the equations).
// apply_springs, active_energy_springs and fit_springs are declared by the element list in
// forces/elements.hpp.
#pragma once
#include "occusim/forces/elements.hpp"
#include "occusim/model/data.hpp"
#include "occusim/model/model.hpp"

namespace occusim::forces {

// Elastic energy [J] stored in all springs at the pose in d (requires kinematics): the potential
// whose negative gradient the elastic forces are.
double spring_energy(const model::Model& m, const model::Data& d);

}  // namespace occusim::forces
