// `injury:` section (scenario.hpp InjurySpec; docs/injury.md).
#include <algorithm>

#include "occusim/scenario/load_parts.hpp"

namespace occusim::scenario::detail {

namespace {

// A joint name -> kept in `out`, with a "did you mean" error when no segment has that joint.
void read_joint_ref(Reader& r, const Field& f, const model::Model& m, std::string& out) {
  const auto name = r.string(f);
  if (!name) return;
  std::vector<std::string> joints;
  for (const auto& s : m.segments) joints.push_back(s.joint_name);
  if (std::find(joints.begin(), joints.end(), *name) != joints.end()) {
    out = *name;
    return;
  }
  std::string msg = "unknown joint \"" + *name + "\"";
  if (const auto near = suggest(*name, joints)) msg += "; did you mean \"" + *near + "\"?";
  r.error(f, msg + " expected one of: " + closest_names(*name, joints));
}

}  // namespace

void read_injury(Reader& r, const Field& root, const model::Model& m, InjurySpec& out) {
  const auto f = r.optional(root, "injury");
  if (!f || !r.expect_map(*f)) return;
  r.check_keys(*f, {"head", "chest", "upper_neck", "femur_left", "femur_right", "neck_moment_offset"});
  for (const auto& [key, dst] : {std::pair{"head", &out.head}, std::pair{"chest", &out.chest}}) {
    if (const auto g = r.optional(*f, key))
      if (const auto k = read_segment_ref(r, *g, m)) *dst = m.segments[static_cast<std::size_t>(*k)].name;
  }
  for (const auto& [key, dst] : {std::pair{"upper_neck", &out.upper_neck}, std::pair{"femur_left", &out.femur_left},
                                 std::pair{"femur_right", &out.femur_right}}) {
    if (const auto g = r.optional(*f, key)) read_joint_ref(r, *g, m, *dst);
  }
  r.get(*f, "neck_moment_offset", out.neck_moment_offset, Limit::NonNegative);
}

}  // namespace occusim::scenario::detail
