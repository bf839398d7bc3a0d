#include "occusim/model/spring.hpp"

#include "occusim/model/model.hpp"

namespace occusim::model {

void register_springs(Model& m) {
  for (Spring& s : m.springs) {
    const int index = static_cast<int>(&s - m.springs.data());
    s.channel_offset = static_cast<int>(m.element_channels.size());
    const std::string pre = "spring." + s.name + ".";
    m.element_channels.push_back({pre + "length", "m", {}, index});
    m.element_channels.push_back({pre + "force", "N", {}, index});
    for (const char* axis : {"x", "y", "z"})
      m.element_channels.push_back({pre + "force_on_from.veh." + axis, "N", {}, index});
  }
}

}  // namespace occusim::model
