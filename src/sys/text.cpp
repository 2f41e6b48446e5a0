#include "sys/text.hpp"

#include <cstdio>

namespace sys {
namespace {

void append_hex(std::string& out, unsigned char c) {
  char buf[5];
  std::snprintf(buf, sizeof buf, "\\x%02x", c);
  out += buf;
}

}  // namespace

std::string escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool c1 = c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                    static_cast<unsigned char>(text[i + 1]) <= 0x9F;
    if (c1) {  // U+0080..U+009F: CSI (U+009B) and friends act like ESC sequences on some terminals
      append_hex(out, c);
      append_hex(out, static_cast<unsigned char>(text[++i]));
    } else if (c < 0x20 || c == 0x7F) {
      append_hex(out, c);
    } else {
      out += char(c);
    }
  }
  return out;
}

std::string short_token(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return escaped(text);
  std::size_t cut = max_bytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
  return escaped(text.substr(0, cut)) + "...";
}

}  // namespace sys
