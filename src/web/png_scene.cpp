// PNG chunks (ISO/IEC 15948 §5.3): a 4-byte big-endian length, a 4-byte type, the data, and a CRC-32
// of type and data. Each chunk is checked against the bytes left before it is looked at.
#include "web/png_scene.hpp"

#include <array>
#include <cstdint>

namespace web {
namespace {

constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
constexpr std::string_view kKeyword("orientlab:scene\0", 16);  // tEXt: keyword, NUL, text

std::uint32_t read_u32(std::string_view b, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) << 24 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 2])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 3]));
}

std::uint32_t crc32(std::string_view bytes) {  // ISO 3309, as zlib's crc32
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (const char ch : bytes) c = table[(c ^ static_cast<unsigned char>(ch)) & 0xffu] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

[[noreturn]] void fail(const std::string& what, std::size_t at) {
  throw PngError(what + " (byte " + std::to_string(at) + ")");
}

}  // namespace

bool looks_like_png(std::string_view bytes) { return bytes.substr(0, kSignature.size()) == kSignature; }

std::string png_scene_text(std::string_view bytes) {
  if (!looks_like_png(bytes)) throw PngError("not a PNG (no PNG signature)");
  std::string scene;
  bool found = false;
  for (std::size_t at = kSignature.size();;) {
    if (bytes.size() - at < 12) fail("the PNG ends inside a chunk header, before IEND", at);
    const std::size_t length = read_u32(bytes, at);
    if (length > bytes.size() - at - 12) fail("a chunk runs past the end of the file", at);
    const std::string_view type_and_data = bytes.substr(at + 4, 4 + length);
    if (crc32(type_and_data) != read_u32(bytes, at + 8 + length)) fail("a chunk's CRC is wrong", at);
    const std::string_view type = type_and_data.substr(0, 4), data = type_and_data.substr(4);
    if (type == "IEND") break;
    if (type == "tEXt" && !found && data.substr(0, kKeyword.size()) == kKeyword) {
      scene = data.substr(kKeyword.size());  // (its size is checked where it is parsed)
      found = true;
    }
    at += 12 + length;
  }
  if (!found) throw PngError("has no embedded scene (orientlab:scene): it was not written by orientlab");
  return scene;
}

}  // namespace web
