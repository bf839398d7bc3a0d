#include "occusim/model/spring.hpp"

#include "occusim/model/model.hpp"

namespace occusim::model {

void register_springs(Model& m) {
  for (Spring& s : m.springs) {
    const int index = static_cast<int>(&s - m.springs.data());
    auto& ch = m.element_channels;
    const auto add = [&](const std::string& name, const char* unit) {
      ch.push_back({name, unit, ElementKind::springs, index});
      return static_cast<int>(ch.size()) - 1;
    };
    const std::string pre = "spring." + s.name + ".";
    s.channels.length = add(pre + "length", "m");
    s.channels.force = add(pre + "force", "N");
    s.channels.force_on_from = static_cast<int>(ch.size());
    for (const char* axis : {"x", "y", "z"}) add(pre + "force_on_from.veh." + axis, "N");
  }
}

}  // namespace occusim::model
