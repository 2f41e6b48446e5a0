// The scene parser on any bytes: a ParseError or a scene; a scene written out parses back to the
// same scene (write_scene's promise, scene/json.hpp) and writes the same text again; and resolving
// it throws nothing but resolve's one documented refusal, orient::InvalidRotation: a motion that has no
// rotation to give (an Euler integration through gimbal lock, an nlerp through zero), which
// `orientlab render` reports with exit 2 (scene/resolve.hpp). The parser has refused every invalid orientation.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.hpp"
#include "orient/types.hpp"
#include "scene/json.hpp"
#include "scene/resolve.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  scene::Scene s;
  try {
    s = scene::parse_scene(text, "fuzz.json");
  } catch (const scene::ParseError&) {
    return 0;  // refused with a message: what bad input should get
  }
  const std::string written = scene::write_scene(s);
  scene::Scene again;
  try {
    again = scene::parse_scene(written, "written.json");
  } catch (const scene::ParseError& e) {
    fuzz::fail(std::string("a written scene does not parse: ") + e.what() + "\n" + written);
  }
  fuzz::check(again == s, "parse(write(s)) != s:\n" + written);
  fuzz::check(scene::write_scene(again) == written, "write(parse(write(s))) != write(s)");
  try {
    (void)scene::resolve(s);  // any other exception escapes: libFuzzer reports it
  } catch (const orient::InvalidRotation&) {
  }
  return 0;
}
