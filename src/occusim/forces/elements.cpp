#include "occusim/forces/elements.hpp"

#include <algorithm>

namespace occusim::forces {

void apply_elements(const model::Model& m, const model::State& s, model::Data& d) {
  d.wdot.setZero();
#define OCCUSIM_APPLY(name, Storage, section, second, hint) apply_##name(m, s, d);
  OCCUSIM_FORCE_ELEMENTS(OCCUSIM_APPLY)
#undef OCCUSIM_APPLY
}

ActiveEnergy active_energy(const model::Model& m, const model::Data& d) {
  ActiveEnergy total;
  const auto add = [&total](const ActiveEnergy& e) {
    total.energy += e.energy;
    total.intrusion_speed = std::max(total.intrusion_speed, e.intrusion_speed);
  };
#define OCCUSIM_ACTIVE_ENERGY(name, Storage, section, second, hint) add(active_energy_##name(m, d));
  OCCUSIM_FORCE_ELEMENTS(OCCUSIM_ACTIVE_ENERGY)
#undef OCCUSIM_ACTIVE_ENERGY
  return total;
}

}  // namespace occusim::forces
