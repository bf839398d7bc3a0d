#include "occusim/io/text.hpp"

#include <cstdio>

namespace occusim::io {

namespace {

void escape_byte(unsigned char c, std::string& out) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02X", c);
  out += buf;
}

// The length of the valid UTF-8 sequence starting at s[i] (RFC 3629: no overlong forms, no
// surrogates, at most U+10FFFF), or 0 when it is not one.
std::size_t utf8_length(std::string_view s, std::size_t i, unsigned& code) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;
  unsigned min = 0;
  if (c >= 0xC2 && c <= 0xDF) n = 2, code = c & 0x1Fu, min = 0x80;
  else if (c >= 0xE0 && c <= 0xEF) n = 3, code = c & 0x0Fu, min = 0x800;
  else if (c >= 0xF0 && c <= 0xF4) n = 4, code = c & 0x07u, min = 0x10000;
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xC0u) != 0x80u) return 0;
    code = (code << 6) | (b & 0x3Fu);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return n;
}

}  // namespace

std::string printable(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += s[i];
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x80) {
      escape_byte(c, out);  // C0 controls and DEL
    } else {
      unsigned code = 0;
      const std::size_t n = utf8_length(s, i, code);
      if (n == 0) {
        escape_byte(c, out);  // not UTF-8: a raw 0x9B is CSI on an 8-bit terminal
      } else if (code <= 0x9F) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04X", code);  // C1 controls (U+0080..U+009F)
        out += buf;
        i += n - 1;
      } else {
        out.append(s.substr(i, n));
        i += n - 1;
      }
    }
  }
  return out;
}

}  // namespace occusim::io
