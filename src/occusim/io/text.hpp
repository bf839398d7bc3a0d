// Text from a file shown on a terminal or written into one line of an output: control characters
// (ANSI escapes, newlines, carriage returns, DEL) are shown as C escapes, so that a scenario key or a
// file's content can neither move the cursor, recolour the terminal nor forge another line.
#pragma once
#include <string>
#include <string_view>

namespace occusim::io {

// S with every byte below 0x20 and 0x7F written as \n, \r, \t or \xNN; other bytes (UTF-8) kept.
std::string printable(std::string_view s);

}  // namespace occusim::io
