#include "render_test_util.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include <glad/gl.h>

namespace render_test {

namespace {

std::map<platform::Backend, std::unique_ptr<platform::OffscreenRenderer>>& renderers() {
  static std::map<platform::Backend, std::unique_ptr<platform::OffscreenRenderer>> all;
  return all;
}

// The contexts must go before main returns: at exit Mesa has already stopped its worker threads,
// and destroying a context then waits for them forever.
struct DestroyContexts : ::testing::Environment {
  void TearDown() override { renderers().clear(); }
};
const auto* const kRegistered = ::testing::AddGlobalTestEnvironment(new DestroyContexts);

}  // namespace

platform::OffscreenRenderer& offscreen(platform::Backend backend) {
  (void)kRegistered;
  auto& r = renderers()[backend];
  if (!r) r = std::make_unique<platform::OffscreenRenderer>(backend);
  r->context().make_current();
  return *r;
}

Blob find_pixels(const pixels::Rgba8Image& image, const std::function<bool(glm::vec3)>& is) {
  Blob b;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
      if (!is(glm::vec3(p[0], p[1], p[2]) / 255.0f)) continue;
      ++b.count;
      b.x += x;
      b.y += y;
    }
  if (b.count > 0) {
    b.x /= b.count;
    b.y /= b.count;
  }
  return b;
}

float hue_deg(glm::vec3 c) {
  const float mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  const float d = mx - mn;
  if (d <= 1e-6f) return 0.0f;
  float h;
  if (mx == c.r) h = std::fmod((c.g - c.b) / d, 6.0f);
  else if (mx == c.g) h = (c.b - c.r) / d + 2.0f;
  else h = (c.r - c.g) / d + 4.0f;
  h *= 60.0f;
  return h < 0.0f ? h + 360.0f : h;
}

float saturation(glm::vec3 c) {
  const float mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  return mx > 0.0f ? (mx - mn) / mx : 0.0f;
}

bool is_nose_orange(glm::vec3 c) {
  const float h = hue_deg(c);
  return h > 14.0f && h < 32.0f && saturation(c) > 0.6f && c.r > 0.4f;
}

std::vector<std::uint8_t> read_rect(unsigned fbo, int x, int y, int w, int h) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w * h * 4));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  std::vector<std::uint8_t> flipped(px.size());
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int r = 0; r < h; ++r)
    std::copy_n(px.begin() + static_cast<std::ptrdiff_t>(r * row), row,
                flipped.begin() + static_cast<std::ptrdiff_t>((h - 1 - r) * row));
  return flipped;
}

}  // namespace render_test
