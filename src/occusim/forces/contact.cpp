#include "occusim/forces/contact.hpp"

#include <algorithm>
#include <cmath>

#include "occusim/forces/elements.hpp"

namespace occusim::forces {

void apply_contacts(const model::Model& m, const model::State& s, model::Data& d) {
  apply_plane_contacts(m, s, d);
  apply_pair_contacts(m, s, d);
}

void fit_contacts(model::Model&, const model::Data&, std::vector<FitProblem>&) {}  // no derived constants

// A plane's prescribed intrusion moves it into the occupant at the largest slope of its table.
ActiveEnergy active_energy_contacts(const model::Model& m, const model::Data&) {
  ActiveEnergy e;
  for (const model::ContactPlane& p : m.contacts.planes)
    for (std::size_t i = 1; i < p.intrusion.x.size(); ++i)
      e.intrusion_speed = std::max(e.intrusion_speed, std::abs((p.intrusion.y[i] - p.intrusion.y[i - 1]) /
                                                               (p.intrusion.x[i] - p.intrusion.x[i - 1])));
  return e;
}

}  // namespace occusim::forces
