// The scene inside an orientlab PNG (its `orientlab:scene` tEXt chunk), read from the file's bytes
// without decoding the image: the page has no image library, and only the text is wanted. The
// bytes are untrusted (a file dropped on or picked in the page).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace web {

class PngError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

bool looks_like_png(std::string_view bytes);  // the 8-byte PNG signature

// The text of the `orientlab:scene` chunk. Throws PngError saying what is wrong and at which byte: no
// PNG signature, a chunk running past the end or with a wrong CRC, no IEND, or no embedded scene.
std::string png_scene_text(std::string_view bytes);

}  // namespace web
