#include "render/read_pixels.hpp"

#include <algorithm>
#include <cstddef>

#include "render/gl.hpp"

namespace render {

void read_pixels(int width, int height, pixels::Rgba8Image& image) {
  image.width = width;
  image.height = height;
  const std::size_t row = image.stride();
  image.rgba.resize(row * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  const auto row_at = [&](int y) { return image.rgba.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row); };
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom)  // flipped in place
    std::swap_ranges(row_at(top), row_at(top) + static_cast<std::ptrdiff_t>(row), row_at(bottom));
}

void make_opaque(pixels::Rgba8Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
}

}  // namespace render
