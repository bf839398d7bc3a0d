#include "occusim/setup/fit_elements.hpp"

#include "occusim/dynamics/kinematics.hpp"
#include "occusim/model/data.hpp"

namespace occusim::setup {

std::vector<forces::FitProblem> fit_elements(model::Model& m, const model::State& s) {
  model::Data d(m);
  dynamics::vehicle_kinematics(m, s, d);
  dynamics::kinematics(m, s, d);
  std::vector<forces::FitProblem> problems;
#define OCCUSIM_FIT(name, Storage, section, second, hint) forces::fit_##name(m, d, problems);
  OCCUSIM_FORCE_ELEMENTS(OCCUSIM_FIT)
#undef OCCUSIM_FIT
  return problems;
}

std::vector<forces::FitProblem> fit_elements(model::Model& m) { return fit_elements(m, model::initial_state(m)); }

}  // namespace occusim::setup
