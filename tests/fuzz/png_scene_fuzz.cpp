// The page's PNG chunk reader (src/web/png_scene.cpp: a file dropped on or picked in the page): any
// bytes give a web::PngError or the text of an `orientlab:scene` tEXt chunk that lies inside them;
// that text is then parsed as the page parses it (untrusted: built-in meshes only), where a
// ParseError is fine.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "scene/json.hpp"
#include "web/png_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::string text;
  try {
    text = web::png_scene_text(bytes);
  } catch (const web::PngError&) {
    return 0;
  }
  fuzz::check(web::looks_like_png(bytes), "a scene from bytes without the PNG signature");
  const std::string chunk_start = std::string("tEXtorientlab:scene", 19) + '\0' + text;
  fuzz::check(bytes.find(chunk_start) != std::string_view::npos,
              "a scene of " + std::to_string(text.size()) + " bytes that is no tEXt chunk of the file");
  try {
    (void)scene::parse_embedded_scene(text, "/untrusted/fuzz.png:orientlab:scene");
  } catch (const scene::ParseError&) {
  }
  return 0;
}
