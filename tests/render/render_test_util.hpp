// Helpers shared by the renderer tests (render_test_util): one offscreen renderer per backend for the whole run,
// and pixel classification by colour.
#pragma once

#include <glm/glm.hpp>

#include <functional>
#include <cstdint>
#include <memory>
#include <vector>

#include "platform/offscreen_render.hpp"

namespace render_test {

platform::OffscreenRenderer& offscreen(platform::Backend backend = platform::Backend::osmesa);

// The rectangle (x, y, w, h) of framebuffer `fbo` (y up, GL's) as RGBA8, top row first (as pixels::Rgba8Image).
std::vector<std::uint8_t> read_rect(unsigned fbo, int x, int y, int w, int h);

struct Blob {
  int count = 0;
  double x = 0, y = 0;  // centroid, pixels, y down
};

// The pixels for which `is` holds (given RGB in [0, 1]).
Blob find_pixels(const pixels::Rgba8Image& image, const std::function<bool(glm::vec3)>& is);

// Hue in degrees [0, 360) and saturation (HSV) of a colour.
float hue_deg(glm::vec3 c);
float saturation(glm::vec3 c);

// The airplane's orange nose cone (hue ~22°), not the red wing tip (0°) nor the gold tail (~44°).
bool is_nose_orange(glm::vec3 c);

}  // namespace render_test
