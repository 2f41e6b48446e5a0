// Test-only tool: renders a few reference frames offscreen and writes them as raw RGBA files
// (convert with ImageMagick: `convert -size WxH -depth 8 rgba:F.rgba F.png`) so a developer can
// look at what the renderer draws. Usage: orientlab_render_dump OUT_DIR [osmesa|egl]
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <glm/gtc/constants.hpp>

#include "platform/offscreen_render.hpp"
#include "render/overlays.hpp"

namespace {

void write(const pixels::Rgba8Image& image, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(image.rgba.data()), static_cast<std::streamsize>(image.rgba.size()));
  std::printf("%s %dx%d\n", path.c_str(), image.width, image.height);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR [osmesa|egl]\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  platform::OffscreenRenderer offscreen(platform::parse_backend(argc > 2 ? argv[2] : "osmesa"));
  std::printf("%s\n", offscreen.context().description().c_str());
  render::FrameDesc f;
  f.width = 640;
  f.height = 480;
  write(offscreen.render(f), dir + "/default.rgba");

  render::FrameDesc g = f;
  g.gimbal = render::GimbalRings{{2, 1, 0}, true, {0.5, 0.35, 0.3}, false};
  g.body = render::overlay::gimbal_ring_poses(*g.gimbal)[2].frame;
  write(offscreen.render(g), dir + "/gimbal.rgba");

  render::FrameDesc big = g;
  big.width = 1280;
  big.height = 720;
  big.camera.distance = 5.0;
  write(offscreen.render(big), dir + "/gimbal_1280.rgba");

  render::FrameDesc lock = g;
  lock.gimbal->angles_rad = {0.4, glm::half_pi<double>(), 0.3};
  lock.gimbal->locked = true;
  lock.body = render::overlay::gimbal_ring_poses(*lock.gimbal)[2].frame;
  write(offscreen.render(lock), dir + "/lock.rgba");

  // Interpolation from key A to key B: the keys as ghosts, the body at t = 0.5 by matrix lerp
  // (the "NO!" slide: visibly squashed).
  render::FrameDesc ghosts = f;
  const glm::dmat3 key_a(1.0);
  const glm::dmat3 key_b = render::overlay::axis_rotation(2, 2.2) * render::overlay::axis_rotation(0, 1.0);
  ghosts.body = 0.5 * key_a + 0.5 * key_b;
  ghosts.ghosts.push_back({key_a, {0.35f, 0.55f, 0.95f}, 0.35f});
  ghosts.ghosts.push_back({key_b, {0.95f, 0.45f, 0.35f}, 0.35f});
  render::Trail trail;
  for (int k = 0; k <= 64; ++k) {
    const double t = 2.2 * k / 64.0;
    trail.points.push_back(glm::dvec3(std::cos(t), std::sin(t), 0.0));
  }
  ghosts.trails.push_back(trail);
  write(offscreen.render(ghosts), dir + "/ghosts.rgba");

  render::FrameDesc dark = f;
  dark.background = {0.08f, 0.09f, 0.11f, 1.0f};
  dark.body = render::overlay::axis_rotation(1, -0.4) * render::overlay::axis_rotation(0, 0.6);
  dark.body = render::overlay::axis_rotation(2, 0.8) * dark.body;
  write(offscreen.render(dark), dir + "/dark.rgba");

  render::FrameDesc shear = f;
  shear.body = glm::dmat3(1.0, 0.0, 0.0, 0.6, 1.0, 0.0, 0.3, 0.0, 0.5);
  write(offscreen.render(shear), dir + "/shear.rgba");
  return 0;
}
