#pragma once
// The one pixel type of the program: what the renderer reads back, what a PNG or GIF holds, what
// golden images are compared as. Pixels only — no GL, no file format — so the renderer and the image
// layer both use it and nothing is copied between types on the way from a frame to a file.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pixels {

// 8-bit RGBA, straight alpha, top row first (PNG order), rows packed: row y starts at y * stride().
struct Rgba8Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  std::size_t stride() const { return static_cast<std::size_t>(width) * 4; }  // bytes per row
  // Whether `rgba` holds exactly width × height pixels (a decoder's or a caller's buffer may not).
  bool size_matches() const { return rgba.size() == stride() * static_cast<std::size_t>(height); }
  bool operator==(const Rgba8Image&) const = default;
};

}  // namespace pixels
