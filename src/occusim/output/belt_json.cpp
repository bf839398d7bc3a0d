// model.json "belts": the routing points in webbing order, each a vehicle anchor (vehicle axes,
// from the vehicle origin) or a body point (segment name, from G_k in segment axes); its parts and
// its tension channel.
#include "occusim/output/element_json.hpp"

namespace occusim::output {

using nlohmann::json;

void describe_belts(const model::Model& m, json& geometry) {
  std::vector<std::string> names;
  for (const auto& s : m.segments) names.push_back(s.name);
  json out = json::array();
  for (const auto& b : m.belts) {
    json pts = json::array();
    for (std::size_t i = 0; i < b.points.size(); ++i) {
      const auto& p = b.points[i];
      json j = {{"name", model::belt_point_label(b, static_cast<int>(i), names)}};
      if (p.on_body())
        j.update({{"segment", m.segments[p.segment].name}, {"p_K", vec_json(p.p)}});  // from G_k, segment axes
      else
        j.update({{"segment", "vehicle"}, {"p_V", vec_json(p.p)}});  // from the vehicle origin, vehicle axes
      pts.push_back(std::move(j));
    }
    json parts = json::array();
    for (const auto& part : b.parts) parts.push_back({{"name", part.name}, {"from", part.from}, {"to", part.to}});
    out.push_back({{"name", b.name},
                   {"points", pts},
                   {"parts", parts},
                   {"tension_channel", m.element_channels[static_cast<std::size_t>(b.channels.tension)].name}});
  }
  geometry["belts"] = std::move(out);
}

}  // namespace occusim::output
