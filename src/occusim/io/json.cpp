#include "occusim/io/json.hpp"

#include <stdexcept>

#include "occusim/io/files.hpp"

namespace occusim::io {

namespace {

struct TooDeep {};  // thrown out of the parser callback, before the next level is built

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::string& source) {
  const nlohmann::json::parser_callback_t limit_depth = [](int depth, nlohmann::json::parse_event_t event,
                                                           nlohmann::json&) {
    if (depth > kMaxJsonDepth && (event == nlohmann::json::parse_event_t::object_start ||
                                  event == nlohmann::json::parse_event_t::array_start))
      throw TooDeep{};
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), limit_depth);
  } catch (const TooDeep&) {
    throw std::runtime_error(source + ": not valid here: JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                             " levels (far deeper than any file occusim writes)");
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for a number like 7e070042
    throw std::runtime_error(source + ": not valid JSON: " + e.what());
  }
}

nlohmann::json read_json_file(const std::string& path) { return parse_json(read_regular_file(path, kMaxDataBytes), path); }

}  // namespace occusim::io
