// `springs:` section of a scenario -> model::Model::springs (model/spring.hpp, docs/springs.md).
//
//   springs:
//     - name: left_hand_on_wheel              # letters, digits, '_', '-' (part of channel names)
//       from: {segment: forearm_left, point: [0, 0, 0.17]}   # segment axes, from its mass centre [m]
//       to: {vehicle: [0.25, -0.19, -0.62]}                    # vehicle axes, from the vehicle origin [m]
//       length: 0.0          # free length [m], required
//       stiffness: 2000      # N/m, required
//       damping: 20          # N s/m (default 0)
//       tension_only: false  # true: a strap, no force while slack
#include "occusim/scenario/load_parts.hpp"

namespace occusim::scenario::detail {

namespace {

void read_spring_end(Reader& r, const Field& spring, const char* key, const model::Model& m, model::SpringEnd& out) {
  const auto f = r.required(spring, key);
  if (!f || !r.expect_map(*f)) return;
  r.check_keys(*f, {"vehicle", "segment", "point"});
  read_attachment_point(r, *f, m, out.segment, out.p);
}

bool read_spring_element(Reader& r, const Field& f, const model::Model& m, model::Spring& s) {
  if (!r.expect_map(f)) return false;
  const std::size_t errors = r.error_count();
  r.check_keys(f, {"name", "from", "to", "length", "stiffness", "damping", "tension_only"});
  if (const auto n = r.required(f, "name"))
    if (const auto name = read_channel_name(r, *n)) s.name = *name;
  for (const model::Spring& other : m.springs)
    if (!s.name.empty() && other.name == s.name) r.error(*r.optional(f, "name"), "duplicate spring name \"" + s.name + "\"");
  read_spring_end(r, f, "from", m, s.end[0]);
  read_spring_end(r, f, "to", m, s.end[1]);
  if (r.error_count() == errors && s.end[0].segment == s.end[1].segment)
    r.error(f, s.end[0].on_body() ? "both ends are on segment \"" + m.segments[s.end[0].segment].name +
                                        "\"; a spring within one rigid segment exerts no load"
                                  : "both ends are fixed in the vehicle; a spring needs at least one end on a segment");
  if (const auto l = r.required(f, "length"))
    if (const auto v = r.number(*l, Limit::NonNegative)) s.length = *v;
  if (const auto k = r.required(f, "stiffness"))
    if (const auto v = r.number(*k, Limit::NonNegative)) s.stiffness = *v;
  r.get(f, "damping", s.damping, Limit::NonNegative);
  r.get(f, "tension_only", s.tension_only);
  return r.error_count() == errors;
}

}  // namespace

void read_springs(Reader& r, const Field& root, model::Model& m) {
  const auto list = r.optional(root, "springs");
  if (!list || !r.expect_list(*list)) return;
  for (const Field& item : r.items(*list)) {
    model::Spring s;
    if (read_spring_element(r, item, m, s)) m.springs.push_back(std::move(s));
  }
}

}  // namespace occusim::scenario::detail
