// The PNG reader with its embedded scene (what `render --from-png` and `golden check` read, after
// read_png has read the file's bytes): any bytes give an image::Error or an image whose pixel buffer
// is width × height × 4; an embedded scene is then parsed (a ParseError is fine) and resolved, as
// render --from-png does.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "image/image.hpp"
#include "scene/json.hpp"
#include "scene/resolve.hpp"

// The OpenImageIO plugin is loaded here, not by the first input: its dlopen takes seconds on a loaded
// machine, which libFuzzer would count against that input as a timeout.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  try {
    (void)image::decode_png("", "fuzz.png");
  } catch (const image::Error&) {
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  image::Png png;
  try {
    png = image::decode_png(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.png");
  } catch (const image::Error&) {
    return 0;
  }
  const auto& img = png.image;
  fuzz::check(img.width > 0 && img.height > 0 &&
                  img.rgba.size() == static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4,
              "an image of " + std::to_string(img.width) + "x" + std::to_string(img.height) + " with " +
                  std::to_string(img.rgba.size()) + " bytes");
  if (!png.scene_json) return 0;
  try {
    (void)scene::resolve(scene::parse_scene(*png.scene_json, "fuzz.png:orientlab:scene"));
  } catch (const scene::ParseError&) {
  }
  return 0;
}
