// The page's screenshot: app::take_screenshot (app.hpp) in the browser keeps the frame's pixels and
// its scene JSON here instead of writing a file; page.js makes them a PNG carrying the scene in the
// same `orientlab:scene` text chunk as the desktop's, so `orientlab render --from-png` reproduces it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace web {

struct Screenshot {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first, opaque
  std::string scene_json;
};

Screenshot& last_screenshot();

}  // namespace web
