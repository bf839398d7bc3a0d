// A validating reader over yaml-cpp nodes. Each value carries its key path ("segments[3].joint.type")
// and its source mark, so any mistake becomes a Diagnostic with file, line, column and path.
// Readers never throw on bad input: they record a diagnostic and return std::nullopt / false, so a
// loader can go on and report every mistake in a file at once.
#pragma once
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "occusim/math/types.hpp"
#include "occusim/scenario/scenario.hpp"

namespace occusim::scenario {

// A node with the key path that led to it.
// Construct a Field, never assign to one that holds a node: YAML::Node's assignment writes the
// right-hand side through into the node it refers to (yaml-cpp's reference semantics), which
// changes the document for every other Field sharing that node.
struct Field {
  YAML::Node node;
  std::string path;      // "" for the document root
  YAML::Mark mark;       // where the value is (the key's mark when the value is empty)
  YAML::Mark key_mark = YAML::Mark::null_mark();  // where its key is (null for list items and the root)
};

using Names = std::initializer_list<std::string_view>;

enum class Limit { Any, Positive, NonNegative };

class Reader {
 public:
  Reader(std::string file, std::vector<Diagnostic>& sink) : file_(std::move(file)), sink_(&sink) {}
  const std::string& file() const { return file_; }
  // A reader for another file (e.g. a built-in occupant's data) reporting to the same sink.
  Reader for_file(std::string file) const { return Reader(std::move(file), *sink_); }
  std::size_t error_count() const { return sink_->size(); }

  void error(const YAML::Mark& mark, const std::string& path, std::string message);
  void error(const Field& at, std::string message) { error(at.mark, at.path, std::move(message)); }
  // Where `at` is (file, line, column, path), message empty: for a check made after loading.
  Diagnostic site(const Field& at) const { return located(at.mark, at.path); }
  // Reports at a site taken earlier with site() (in whichever file it was read).
  void error(Diagnostic at, std::string message) {
    at.message = std::move(message);
    sink_->push_back(std::move(at));
  }

  // Structure. expect_* report an error (saying what was found) unless the node has that shape.
  bool expect_map(const Field& f);
  bool expect_list(const Field& f, std::size_t min_size = 0);
  // A key of a map (nullopt when absent or when `map` is not a map); required also reports absence.
  std::optional<Field> optional(const Field& map, std::string_view key) const;
  std::optional<Field> required(const Field& map, std::string_view key);
  // Flags keys not in `allowed` ("did you mean ...?"), duplicate keys and non-scalar keys.
  // `what` names the keys in messages ("unknown segment ..." for a map keyed by segment names).
  void check_keys(const Field& map, Names allowed);
  void check_keys(const Field& map, const std::vector<std::string>& allowed, std::string_view what = "key");
  std::vector<Field> items(const Field& list) const;  // list elements, paths "list[i]"

  // Values: std::nullopt after reporting a mistake (wrong type, non-finite number, out of range).
  std::optional<double> number(const Field& f, Limit limit = Limit::Any);
  std::optional<std::string> string(const Field& f);
  std::optional<std::vector<double>> numbers(const Field& f, std::size_t n, Limit limit = Limit::Any);
  std::optional<Vec3> vec3(const Field& f, Limit limit = Limit::Any);
  // A string that must be one of `allowed`; the error ("unknown <what> ...") lists them and suggests
  // the closest for a typo.
  std::optional<std::string> choice(const Field& f, Names allowed, std::string_view what = "value");

  // Optional map entries read into `out` (left unchanged when absent or invalid). True if set.
  bool get(const Field& map, std::string_view key, double& out, Limit limit = Limit::Any);
  bool get(const Field& map, std::string_view key, Vec3& out, Limit limit = Limit::Any);
  bool get(const Field& map, std::string_view key, std::string& out);
  bool get(const Field& map, std::string_view key, bool& out);  // `true` or `false`

 private:
  std::string file_;
  std::vector<Diagnostic>* sink_;
  Diagnostic located(const YAML::Mark& mark, const std::string& path) const;
};

// Short description of what a node holds, for "found ..." messages: `the string "abc"`, `a map`,
// `a list of 2 items`, `nothing`.
std::string describe(const YAML::Node& node);

// Optimal-string-alignment (restricted Damerau-Levenshtein) distance: insertions, deletions,
// substitutions and transpositions of adjacent characters each cost 1.
int edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word` if it is a case variant or within edit distance 2 (and not a
// complete rewrite of a short word); nullopt otherwise.
std::optional<std::string> suggest(std::string_view word, const std::vector<std::string>& candidates);

// "a, b, c"
std::string join(const std::vector<std::string>& words, std::string_view sep = ", ");

// At most this many names are listed in a message (a model may have thousands of segments).
inline constexpr std::size_t kMaxListedNames = 5;
// The names of a file (segments, joints, surfaces, columns) for "expected one of: ...": all of them
// up to kMaxListedNames, else the kMaxListedNames closest to `word` (closest first) and
// "(and N more)". Fixed vocabularies (keys, joint types, units) are listed with join().
std::string closest_names(std::string_view word, const std::vector<std::string>& names);

// Path helpers: child("a", "b") = "a.b", child("", "b") = "b"; index("a", 3) = "a[3]".
std::string child_path(const std::string& path, std::string_view key);
std::string index_path(const std::string& path, std::size_t i);

// Formats a double compactly (up to 10 significant digits) for messages.
std::string fmt(double v);

}  // namespace occusim::scenario
