// The PNG reader with its embedded scene (what `render --from-png` and `golden check` read): any
// bytes give an image::Error or an image whose pixel buffer is width × height × 4; an embedded
// scene is then parsed (a ParseError is fine) and resolved, as render --from-png does.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "fuzz_check.hpp"
#include "image/image.hpp"
#include "scene/json.hpp"
#include "scene/resolve.hpp"

namespace {

const std::string& input_path() {  // one file per process, rewritten for each input
  static const std::string path = "/tmp/orientlab-png-fuzz-" + std::to_string(getpid()) + ".png";
  return path;
}

}  // namespace

// The OpenImageIO plugin is loaded here, not by the first input: its dlopen takes seconds on a loaded
// machine, which libFuzzer would count against that input as a timeout.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  try {
    (void)image::read_png("/nonexistent/orientlab-fuzz.png");
  } catch (const image::Error&) {
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(input_path().c_str(), "wb");
  if (f == nullptr) fuzz::fail("cannot create " + input_path());
  const bool written = std::fwrite(data, 1, size, f) == size;
  if (std::fclose(f) != 0 || !written) fuzz::fail("cannot write " + input_path());
  image::Png png;
  try {
    png = image::read_png(input_path());
  } catch (const image::Error&) {
    return 0;
  }
  const auto& img = png.image;
  fuzz::check(img.width > 0 && img.height > 0 &&
                  img.pixels.size() == static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4,
              "an image of " + std::to_string(img.width) + "x" + std::to_string(img.height) + " with " +
                  std::to_string(img.pixels.size()) + " bytes");
  if (!png.scene_json) return 0;
  try {
    (void)scene::resolve(scene::parse_scene(*png.scene_json, "fuzz.png:orientlab:scene"));
  } catch (const scene::ParseError&) {
  }
  return 0;
}
