// Shared readers of the force-element sections: tables, force laws, friction, segment names.
#include <algorithm>
#include <cctype>

#include "occusim/scenario/load_parts.hpp"
#include "occusim/scenario/names.hpp"

namespace occusim::scenario::detail {

bool read_table(Reader& r, const Field& f, model::Table& out, bool nonnegative_x) {
  if (!r.expect_list(f, 1)) return false;
  bool ok = true;
  for (const Field& item : r.items(f)) {
    const auto p = r.numbers(item, 2);
    if (!p) {
      ok = false;
      continue;
    }
    if (nonnegative_x && (*p)[0] < 0.0) {
      r.error(item, "x value " + fmt((*p)[0]) + " is negative; the table starts at 0 or later");
      ok = false;
    }
    if (!out.x.empty() && !((*p)[0] > out.x.back())) {
      r.error(item, "x value " + fmt((*p)[0]) + " is not greater than the previous " + fmt(out.x.back()) +
                        "; x values must be strictly increasing");
      ok = false;
    }
    out.x.push_back((*p)[0]);
    out.y.push_back((*p)[1]);
  }
  return ok;
}

bool read_force_law(Reader& r, const Field& f, model::ForceLaw& out, const char* unit_force,
                    const char* unit_deflection) {
  if (!r.expect_map(f)) return false;
  const std::size_t errors = r.error_count();
  r.check_keys(f, {"stiffness", "table", "damping", "permanent_fraction"});
  const auto k = r.optional(f, "stiffness");
  const auto t = r.optional(f, "table");
  if (k && t) r.error(t->key_mark, t->path, "give either `stiffness` or `table`, not both");
  if (!k && !t)
    r.error(f, std::string("missing `stiffness` (") + unit_force + "/" + unit_deflection +
                   ") or `table` ([[deflection " + unit_deflection + ", force " + unit_force + "], ...])");
  if (k)
    if (const auto v = r.number(*k, Limit::Positive)) out.stiffness = *v;
  if (t) read_table(r, *t, out.table);
  r.get(f, "damping", out.damping, Limit::NonNegative);
  if (r.get(f, "permanent_fraction", out.permanent_fraction, Limit::NonNegative) && out.permanent_fraction >= 1.0)
    r.error(*r.optional(f, "permanent_fraction"), "must be below 1 (the fraction of the largest deflection kept)");
  return r.error_count() == errors;
}

bool read_friction(Reader& r, const Field& f, model::Friction& out) {
  const std::size_t errors = r.error_count();
  if (f.node.IsScalar()) {
    if (const auto mu = r.number(f, Limit::NonNegative)) out.mu = *mu;
    return r.error_count() == errors;
  }
  if (!r.expect_map(f)) return false;
  r.check_keys(f, {"mu", "v_slip"});
  if (const auto mu = r.required(f, "mu"))
    if (const auto v = r.number(*mu, Limit::NonNegative)) out.mu = *v;
  r.get(f, "v_slip", out.v_slip, Limit::Positive);
  return r.error_count() == errors;
}

std::string channel_name_error(const std::string& s) {
  return "\"" + s + "\" is not a valid name: " + std::string(kValidNameRule) + " (it becomes part of channel names)";
}

std::optional<std::string> read_channel_name(Reader& r, const Field& f) {
  const auto s = r.string(f);
  if (!s) return std::nullopt;
  if (is_valid_name(*s)) return s;
  r.error(f, channel_name_error(*s));
  return std::nullopt;
}

std::optional<int> read_segment_ref(Reader& r, const Field& f, const model::Model& m) {
  const auto name = r.string(f);
  if (!name) return std::nullopt;
  const int k = m.find_segment(*name);
  if (k >= 0) return k;
  std::vector<std::string> names;
  for (const auto& s : m.segments) names.push_back(s.name);
  std::string msg = "unknown segment \"" + *name + "\"";
  if (const auto near = suggest(*name, names)) msg += "; did you mean \"" + *near + "\"?";
  msg += " expected one of: " + closest_names(*name, names);
  r.error(f, msg);
  return std::nullopt;
}

}  // namespace occusim::scenario::detail
