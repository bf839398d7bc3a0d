// model.json "seat": its surfaces (panels, vehicle axes) and its springs (segment, site from G_k in
// segment axes, surface).
#include "occusim/output/element_json.hpp"

namespace occusim::output {

using nlohmann::json;

void describe_seat(const model::Model& m, json& geometry) {
  json surfaces = json::array();
  for (const auto& s : m.seat.surfaces)
    surfaces.push_back(
        panel_json(s.name, s.point_V, s.normal_V, s.bounded, s.centre_V, s.axis_u_V, s.axis_v_V, s.half_u, s.half_v));
  json springs = json::array();
  for (const auto& s : m.seat.springs)
    springs.push_back({{"name", s.name},
                       {"segment", m.segments[s.segment].name},
                       {"p_K", vec_json(s.point_G)},
                       {"surface", m.seat.surfaces[s.surface].name}});
  geometry["seat"] = {{"surfaces", surfaces}, {"springs", springs}};
}

}  // namespace occusim::output
