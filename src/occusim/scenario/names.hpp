// The one rule for a name that becomes part of a channel name, a CSV column or a file name (a belt,
// a plane, a seat spring, a plot): letters, digits, '_' and '-', not empty. No comma, quote,
// newline, slash, dot or control character can reach a CSV header, a file path or a script.
#pragma once
#include <string_view>

namespace occusim::scenario {

bool is_valid_name(std::string_view name);

// What the rule allows, for messages ("use letters, digits, '_' and '-'").
inline constexpr std::string_view kValidNameRule = "use letters, digits, '_' and '-'";

}  // namespace occusim::scenario
