#pragma once
// Quoting text from untrusted files in messages: never whole lines, never raw control characters.
#include <cstddef>
#include <string>
#include <string_view>

namespace sys {

// `text` with every control character (C0, DEL, and the UTF-8 C1 range U+0080..U+009F) written as \xNN, so a
// message cannot move the terminal's cursor or ring its bell.
std::string escaped(std::string_view text);

// At most `max_bytes` of `text` (cut at a UTF-8 character boundary, "..." appended when cut), escaped.
std::string short_token(std::string_view text, std::size_t max_bytes = 40);

}  // namespace sys
