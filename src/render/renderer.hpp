// The renderer: draws a FrameDesc into its own multisampled framebuffer, resolves it and reads it
// back as RGBA8. Knows no window system: a GL 3.3 core context must be current with glad loaded
// (platform::make_offscreen_context, or the app's GLFW window).
//
// Frame API, so a caller can draw its own UI (Dear ImGui) into the same anti-aliased frame:
//   renderer.begin_frame(desc);   // binds the frame's framebuffer, clears
//   renderer.draw_scene(desc);    // the scene; the framebuffer stays bound ...
//   /* caller draws ImGui here (its GL3 backend draws into the bound framebuffer) */
//   renderer.end_frame();         // resolves the multisampling
//   renderer.present(0, w, h);    // window: copy to the default framebuffer; or read_rgba()
// render(desc) does the first three in one call.
//
// Small multiples: several frames side by side in one multisampled canvas, resolved once —
//   renderer.begin_canvas(w, h, samples, background);   // clears the whole canvas
//   renderer.draw_tile(desc, x, y);   // desc.width × desc.height at (x, y) of the canvas, y from the bottom
//   ...                               // (tiles must not overlap)
//   renderer.resolve_into(0, x0, y0);  // or end_frame() and present()
// One canvas, not one frame per tile: tiles of different sizes (a view's remainder row) would
// re-create the multisampled buffers at every tile, and each resolve is a flush of the driver.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "render/frame.hpp"
#include "render/gl_types.hpp"
#include "render/mesh.hpp"
#include "render/shader.hpp"

namespace render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, rows top-down
};

class Renderer {
 public:
  Renderer();  // compiles the shaders, uploads the built-in meshes; throws ShaderError
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void begin_frame(const FrameDesc& frame);
  void begin_canvas(int width, int height, int samples, glm::vec4 background);  // binds it, clears it
  void draw_tile(const FrameDesc& frame, int x, int y);  // draws the scene in its rectangle
  void draw_scene(const FrameDesc& frame);
  void end_frame();
  void render(const FrameDesc& frame) {
    begin_frame(frame);
    draw_scene(frame);
    end_frame();
  }

  // Copies the resolved frame into `framebuffer` (0 = a window's default framebuffer), scaled to
  // width × height if that differs.
  void present(GLuint framebuffer, int width, int height) const;
  // The same into the rectangle (x, y) … (x + width, y + height) of `framebuffer`, y from the bottom
  // (GL's convention) — small multiples side by side in one window.
  void present(GLuint framebuffer, int x, int y, int width, int height) const;
  // Resolves the multisampled frame (or canvas) straight into the rectangle (x, y) … of `framebuffer`,
  // at its own size — no end_frame() needed: the window saves a full copy per frame. The
  // multisampled pixels stay, so a frame that did not change can be resolved again. Where the driver
  // refuses that blit (another format or sample count), resolves then copies, as end_frame + present.
  // Leaves read_rgba()'s frame as it was (or, after such a fallback, this one).
  void resolve_into(GLuint framebuffer, int x, int y) const;
  // The last resolved frame, top row first.
  Image read_rgba() const;
  // The same into `image`, reusing its buffer (frame sequences, benchmarks: no allocation).
  void read_rgba(Image& image) const;

  int samples() const;      // the multisampling actually used (after clamping), 0 = none
  int max_samples() const;  // GL_MAX_SAMPLES of this context
  GLuint framebuffer() const;  // the framebuffer draw_scene draws into (valid after begin_frame)

  const Mesh& airplane() const;  // the built-in mesh (FrameDesc::mesh == nullptr)

 private:
  void draw_scene(const FrameDesc& frame, int x, int y);  // in the viewport at (x, y), frame's size

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
