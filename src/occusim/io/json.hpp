// JSON read back from a run directory (summary.json, plots.json, model.json): a regular file of
// bounded size, nested no deeper than occusim ever writes (a hostile file 100,000 levels deep
// would otherwise overflow the stack: nlohmann-json's values are built and destroyed recursively).
#pragma once
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace occusim::io {

constexpr int kMaxJsonDepth = 64;  // levels of arrays and objects

// Parses TEXT; throws std::runtime_error("SOURCE: not valid JSON: ...") on a syntax error or nesting
// deeper than kMaxJsonDepth.
nlohmann::json parse_json(std::string_view text, const std::string& source);

// The JSON of a regular file (io::read_regular_file, at most kMaxDataBytes).
nlohmann::json read_json_file(const std::string& path);

}  // namespace occusim::io
