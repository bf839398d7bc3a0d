#include "occusim/scenario/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>

#include "occusim/io/text.hpp"

namespace occusim::scenario {

// ---- Diagnostics -------------------------------------------------------------------------------

std::string Diagnostic::str() const {
  std::string s = file;
  if (line > 0) s += std::string(":") + std::to_string(line) + ":" + std::to_string(column);
  s += ": ";
  if (!path.empty()) s += path + ": ";
  return io::printable(s + message);  // a key or a file's text cannot move the cursor or forge a line
}

namespace {
std::string join_diagnostics(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const Diagnostic& d : ds) {
    if (!s.empty()) s += '\n';
    s += d.str();
  }
  return s;
}
}  // namespace

ScenarioError::ScenarioError(std::vector<Diagnostic> ds)
    : std::runtime_error(join_diagnostics(ds)), diagnostics(std::move(ds)) {}

Diagnostic Reader::located(const YAML::Mark& mark, const std::string& path) const {
  Diagnostic d;
  d.file = file_;
  if (!mark.is_null()) {
    d.line = mark.line + 1;
    d.column = mark.column + 1;
  }
  d.path = path;
  return d;
}

void Reader::error(const YAML::Mark& mark, const std::string& path, std::string message) {
  Diagnostic d = located(mark, path);
  d.message = std::move(message);
  sink_->push_back(std::move(d));
}

// ---- Small helpers -----------------------------------------------------------------------------

std::string child_path(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string index_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string join(const std::vector<std::string>& words, std::string_view sep) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) s += (i ? std::string(sep) : "") + words[i];
  return s;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: return "\"" + node.Scalar() + "\"";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items");
    case YAML::NodeType::Map: return "a map";
    default: return "nothing";
  }
}

int edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

namespace {
std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string> to_strings(Names names) { return {names.begin(), names.end()}; }

// Words longer than this get no suggestion: the edit distance costs the product of the lengths.
constexpr std::size_t kMaxSuggestedLength = 200;

// Edit distance, or 3 (too far for a suggestion) without computing it when the lengths differ by
// more than 2 or a word is too long to be worth it.
int near_distance(std::string_view a, std::string_view b) {
  const std::size_t longer = std::max(a.size(), b.size()), shorter = std::min(a.size(), b.size());
  if (longer - shorter > 2 || longer > kMaxSuggestedLength) return 3;
  return lower(a) == lower(b) ? 0 : edit_distance(a, b);
}
}  // namespace

std::string closest_names(std::string_view word, const std::vector<std::string>& names) {
  if (names.size() <= kMaxListedNames) return join(names);
  std::vector<std::pair<std::size_t, std::size_t>> ranked;  // (length-bounded distance, index)
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::size_t gap = std::max(word.size(), names[i].size()) - std::min(word.size(), names[i].size());
    const bool cheap = std::max(word.size(), names[i].size()) <= kMaxSuggestedLength;
    ranked.emplace_back(cheap ? static_cast<std::size_t>(edit_distance(word, names[i])) : gap, i);
  }
  std::partial_sort(ranked.begin(), ranked.begin() + kMaxListedNames, ranked.end());
  std::vector<std::string> shown;
  for (std::size_t i = 0; i < kMaxListedNames; ++i) shown.push_back(names[ranked[i].second]);
  return join(shown) + " (and " + std::to_string(names.size() - kMaxListedNames) + " more)";
}

std::optional<std::string> suggest(std::string_view word, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  int best_d = 3;
  for (const std::string& c : candidates) {
    const int d = near_distance(word, c);
    const auto longest = static_cast<int>(std::max(word.size(), c.size()));
    if (d < best_d && d < longest) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

// ---- Structure ---------------------------------------------------------------------------------

bool Reader::expect_map(const Field& f) {
  if (f.node.IsMap()) return true;
  error(f, "expected a map of keys, found " + describe(f.node));
  return false;
}

bool Reader::expect_list(const Field& f, std::size_t min_size) {
  if (!f.node.IsSequence()) {
    error(f, "expected a list, found " + describe(f.node));
    return false;
  }
  if (f.node.size() < min_size) {
    error(f, "expected at least " + std::to_string(min_size) + " item(s), found " + describe(f.node));
    return false;
  }
  return true;
}

std::optional<Field> Reader::optional(const Field& map, std::string_view key) const {
  if (!map.node.IsMap()) return std::nullopt;
  for (auto it = map.node.begin(); it != map.node.end(); ++it) {
    if (!it->first.IsScalar() || it->first.Scalar() != key) continue;
    Field f{it->second, child_path(map.path, key), it->second.Mark(), it->first.Mark()};
    if (f.node.IsNull() || f.mark.is_null()) f.mark = f.key_mark;
    return f;
  }
  return std::nullopt;
}

std::optional<Field> Reader::required(const Field& map, std::string_view key) {
  if (!map.node.IsMap()) return std::nullopt;  // the caller has reported the shape
  if (auto f = optional(map, key)) return f;
  const YAML::Mark& at = map.key_mark.is_null() ? map.mark : map.key_mark;
  error(at, child_path(map.path, key), "missing required key `" + std::string(key) + "`");
  return std::nullopt;
}

void Reader::check_keys(const Field& map, Names allowed) { check_keys(map, to_strings(allowed)); }

namespace {
// The fixed key vocabularies are short: only a file's own names (what != "key") need the cap.
std::string expected_names(std::string_view word, const std::vector<std::string>& names, std::string_view what) {
  return what == "key" ? join(names) : closest_names(word, names);
}
}  // namespace

void Reader::check_keys(const Field& map, const std::vector<std::string>& names, std::string_view what) {
  if (!map.node.IsMap()) return;
  std::set<std::string> seen;
  for (auto it = map.node.begin(); it != map.node.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: `it->` returns a temporary proxy
    if (!key.IsScalar()) {
      error(key.Mark(), map.path, "expected a plain key name, found " + describe(key));
      continue;
    }
    const std::string& k = key.Scalar();
    const std::string path = child_path(map.path, k);
    if (!seen.insert(k).second) {
      error(key.Mark(), path, "duplicate key \"" + k + "\"");
    } else if (std::find(names.begin(), names.end(), k) == names.end()) {
      const auto hint = suggest(k, names);
      error(key.Mark(), path,
            "unknown " + std::string(what) + " \"" + k + "\"; " +
                (hint ? "did you mean `" + *hint + "`?" : "expected one of: " + expected_names(k, names, what)));
    }
  }
}

std::vector<Field> Reader::items(const Field& list) const {
  std::vector<Field> out;
  if (!list.node.IsSequence()) return out;
  for (std::size_t i = 0; i < list.node.size(); ++i) {
    const YAML::Node item = list.node[i];
    const YAML::Mark m = item.Mark().is_null() || item.IsNull() ? list.mark : item.Mark();
    out.push_back(Field{item, index_path(list.path, i), m});
  }
  return out;
}

// ---- Values ------------------------------------------------------------------------------------

std::optional<double> Reader::number(const Field& f, Limit limit) {
  double v = 0.0;
  if (!f.node.IsScalar() || !YAML::convert<double>::decode(f.node, v)) {
    // A number too large for a double (1e400) fails to convert: say so rather than "not a number".
    const std::string text = f.node.IsScalar() ? f.node.Scalar() : "";
    char* end = nullptr;
    const bool huge = !text.empty() && std::isinf(std::strtod(text.c_str(), &end)) && *end == '\0';
    error(f, (huge ? "expected a finite number, found " : "expected a number, found ") + describe(f.node));
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    error(f, "expected a finite number, found " + f.node.Scalar());
    return std::nullopt;
  }
  if (v != 0.0 && std::abs(v) < std::numeric_limits<double>::min()) {  // 1/v overflows; no quantity is that small
    error(f, "expected a number of magnitude at least " + fmt(std::numeric_limits<double>::min()) +
                 " or 0, found " + f.node.Scalar() + " (a subnormal number)");
    return std::nullopt;
  }
  if (limit == Limit::Positive && !(v > 0.0)) {
    error(f, "expected a positive number (> 0), found " + f.node.Scalar());
    return std::nullopt;
  }
  if (limit == Limit::NonNegative && v < 0.0) {
    error(f, "expected a non-negative number (>= 0), found " + f.node.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> Reader::string(const Field& f) {
  if (f.node.IsScalar()) return f.node.Scalar();
  error(f, "expected a string, found " + describe(f.node));
  return std::nullopt;
}

std::optional<std::vector<double>> Reader::numbers(const Field& f, std::size_t n, Limit limit) {
  if (!f.node.IsSequence() || f.node.size() != n) {
    error(f, "expected a list of " + std::to_string(n) + " numbers, found " + describe(f.node));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (const Field& item : items(f)) {
    const auto v = number(item, limit);
    ok = ok && v.has_value();
    out.push_back(v.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<Vec3> Reader::vec3(const Field& f, Limit limit) {
  const auto v = numbers(f, 3, limit);
  if (!v) return std::nullopt;
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<std::string> Reader::choice(const Field& f, Names allowed, std::string_view what) {
  const auto s = string(f);
  if (!s) return std::nullopt;
  const std::vector<std::string> names = to_strings(allowed);
  if (std::find(names.begin(), names.end(), *s) != names.end()) return s;
  const auto hint = suggest(*s, names);
  error(f, "unknown " + std::string(what) + " \"" + *s + "\"; " +
               (hint ? "did you mean \"" + *hint + "\"? " : "") + "expected one of: " + join(names));
  return std::nullopt;
}

bool Reader::get(const Field& map, std::string_view key, double& out, Limit limit) {
  const auto f = optional(map, key);
  const auto v = f ? number(*f, limit) : std::nullopt;
  if (v) out = *v;
  return v.has_value();
}

bool Reader::get(const Field& map, std::string_view key, Vec3& out, Limit limit) {
  const auto f = optional(map, key);
  const auto v = f ? vec3(*f, limit) : std::nullopt;
  if (v) out = *v;
  return v.has_value();
}

bool Reader::get(const Field& map, std::string_view key, std::string& out) {
  const auto f = optional(map, key);
  const auto v = f ? string(*f) : std::nullopt;
  if (v) out = *v;
  return v.has_value();
}

bool Reader::get(const Field& map, std::string_view key, bool& out) {
  const auto f = optional(map, key);
  if (!f) return false;
  bool v = false;
  if (!(f->node.IsScalar() && YAML::convert<bool>::decode(f->node, v))) {
    error(*f, "expected true or false, found " + describe(f->node));
    return false;
  }
  out = v;
  return true;
}

}  // namespace occusim::scenario
