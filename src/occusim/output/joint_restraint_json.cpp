// model.json "joint_restraints": each restraint's name, the joint it acts across and its segment.
#include "occusim/output/element_json.hpp"

namespace occusim::output {

using nlohmann::json;

void describe_joint_restraints(const model::Model& m, json& geometry) {
  json out = json::array();
  for (const auto& e : m.joint_restraints) {
    const auto& seg = m.segments[static_cast<std::size_t>(e.segment)];
    out.push_back({{"name", e.name}, {"joint", seg.joint_name}, {"segment", seg.name}});
  }
  geometry["joint_restraints"] = std::move(out);
}

}  // namespace occusim::output
