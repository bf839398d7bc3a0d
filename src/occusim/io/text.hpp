// Text from a file shown on a terminal or written into one line of an output: control characters
// (ANSI escapes, newlines, carriage returns, DEL) are shown as C escapes, so that a scenario key or a
// file's content can neither move the cursor, recolour the terminal nor forge another line.
#pragma once
#include <string>
#include <string_view>

namespace occusim::io {

// S with every C0 control and DEL written as \n, \r, \t or \xNN, every C1 control (U+0080..U+009F)
// as \uNNNN and every byte that is not part of valid UTF-8 as \xNN; other UTF-8 text kept.
std::string printable(std::string_view s);

}  // namespace occusim::io
