// model.json "springs": each spring's two ends, a vehicle point (vehicle axes, from the vehicle
// origin) or a segment point (segment name, from G_k in segment axes), and its force channel.
#include "occusim/output/element_json.hpp"

namespace occusim::output {

using nlohmann::json;

void describe_springs(const model::Model& m, json& geometry) {
  json out = json::array();
  for (const auto& s : m.springs) {
    json ends = json::array();
    for (const model::SpringEnd& e : s.end)
      ends.push_back(e.on_body() ? json{{"segment", m.segments[static_cast<std::size_t>(e.segment)].name},
                                        {"p_K", vec_json(e.p)}}
                                 : json{{"segment", "vehicle"}, {"p_V", vec_json(e.p)}});
    out.push_back({{"name", s.name},
                   {"ends", ends},
                   {"length", s.length},
                   {"force_channel", m.element_channels[static_cast<std::size_t>(s.channels.force)].name}});
  }
  geometry["springs"] = std::move(out);
}

}  // namespace occusim::output
