// model.json "planes": each intrusion plane (a panel, vehicle axes), its intrusion table and
// direction and the segments that may touch it; "contacts": the segment pairs.
#include "occusim/output/element_json.hpp"

namespace occusim::output {

using nlohmann::json;

void describe_contacts(const model::Model& m, json& geometry) {
  json planes = json::array();
  for (const auto& p : m.contacts.planes) {
    json j = panel_json(p.name, p.point_V, p.normal_V, p.bounded, p.centre_V, p.axis_u_V, p.axis_v_V, p.half_u,
                        p.half_v);
    // The plane translates by intrusion(t) * intrusion_dir_V (time [s] -> displacement [m]).
    j["intrusion"] = table_json(p.intrusion);
    j["intrusion_dir_V"] = vec_json(p.intrusion.empty() ? Vec3::Zero() : p.intrusion_dir_V);
    json segs = json::array();
    for (const auto& s : p.segments) segs.push_back(m.segments[s.segment].name);
    j["segments"] = segs;
    planes.push_back(std::move(j));
  }
  json pairs = json::array();
  for (const auto& c : m.contacts.pairs)
    pairs.push_back({{"name", c.name}, {"segments", {m.segments[c.segment[0]].name, m.segments[c.segment[1]].name}}});
  geometry["planes"] = std::move(planes);
  geometry["contacts"] = std::move(pairs);
}

}  // namespace occusim::output
