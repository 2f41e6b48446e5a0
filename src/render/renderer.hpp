// The renderer: draws a FrameDesc into its own multisampled framebuffer, resolves it and reads it
// back as RGBA8. Knows no window system: a GL 3.3 core context must be current with glad loaded
// (platform::make_offscreen_context, or the app's GLFW window).
//
// One frame:
//   renderer.render(desc);          // draws it multisampled and resolves it
//   renderer.read_rgba() / renderer.present(0, w, h)   // read back, or copy into a window
//
// Small multiples: several frames side by side in one multisampled canvas, resolved once —
//   renderer.draw_canvas(w, h, samples, background, {{&a, 0, 0}, {&b, wa, 0}});  // tiles at (x, y), y up
//   renderer.resolve_into(0, x0, y0);  // or end_frame() and present()
// One canvas, not one frame per tile: tiles of different sizes (a view's remainder row) would
// re-create the multisampled buffers at every tile, and each resolve is a flush of the driver.
//
// Every canvas is drawn in two layers: the BACKDROP — each tile's background, ground grid (seen
// from above) and ghosts — then, in the nearer half of the depth range, everything else over it
// (body, axes, gimbal rings, trails, labels; the grid too when the eye is below the ground). So a
// ghost is never in front of the body (onion skins: the keys stay behind the moving body), and a
// backdrop that was the same two canvases running is kept and copied back rather than drawn again
// (backdrop_cache.hpp: while an interpolation plays only its bodies move).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "pixels/rgba8_image.hpp"
#include "render/frame.hpp"
#include "render/gl_types.hpp"
#include "render/mesh.hpp"
#include "render/screen_bounds.hpp"
#include "render/shader.hpp"

namespace render {

struct CanvasBackdrop;  // backdrop_cache.hpp

// A tile of a canvas, at (x, y) in its pixels. Tiles do not overlap: each is drawn in its own
// scissor, and a tile's backdrop may be copied from another's (draw_backdrops).
struct CanvasTile {
  const FrameDesc* frame = nullptr;
  int x = 0, y = 0;
};

class Renderer {
 public:
  Renderer();  // compiles the shaders, uploads the built-in meshes; throws ShaderError
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws `tiles` (each frame at its (x, y) of the canvas, y from the bottom; they must not
  // overlap) into the width × height canvas, cleared to `background`; leaves it bound.
  void draw_canvas(int width, int height, int samples, glm::vec4 background, const std::vector<CanvasTile>& tiles);
  void end_frame();  // resolves the multisampling (what read_rgba and present use), where it changed
  void render(const FrameDesc& frame) {
    draw_canvas(frame.width, frame.height, frame.msaa_samples, frame.background, {{&frame, 0, 0}});
    end_frame();
  }

  // present, resolve_into and read_rgba are not const: each binds framebuffers and leaves GL's bindings changed.
  // Copies the resolved frame into `framebuffer` (0 = a window's default framebuffer), scaled to
  // width × height if that differs.
  void present(GLuint framebuffer, int width, int height);
  // The same into the rectangle (x, y) … (x + width, y + height) of `framebuffer`, y from the bottom
  // (GL's convention) — small multiples side by side in one window.
  void present(GLuint framebuffer, int x, int y, int width, int height);
  // Resolves the multisampled frame (or canvas) into the rectangle (x, y) … of `framebuffer`, at its
  // own size — no end_frame() needed. Only what changed since the last resolve is resolved (into
  // the renderer's single-sampled copy, which is then copied: read_rgba() shows this frame); when
  // most of the canvas moves, all of it straight into `framebuffer` (read_rgba() is then left as it
  // was). Either way the multisampled pixels stay, so a frame that did not change can be resolved
  // again. Where the driver refuses the direct blit (another format or sample count), always the
  // former.
  void resolve_into(GLuint framebuffer, int x, int y);
  // The same, but of the copy only the rectangles `present_only` (canvas pixels, not overlapping)
  // are copied into `framebuffer`: a window that keeps its pixels from frame to frame
  // (app/window_damage.hpp) needs only where it is drawn again. They must hold changes_to_present().
  void resolve_into(GLuint framebuffer, int x, int y, const std::vector<PixelRect>& present_only);
  // What the next resolve_into will change in its target, in canvas pixels: the rectangles it
  // resolves into the copy, or the whole canvas when it resolves straight into the target.
  std::vector<PixelRect> changes_to_present() const;
  // The last resolved frame, top row first.
  pixels::Rgba8Image read_rgba();
  // The same into `image`, reusing its buffer (frame sequences, benchmarks: no allocation).
  void read_rgba(pixels::Rgba8Image& image);

  int samples() const;      // the multisampling actually used (after clamping), 0 = none
  int max_samples() const;  // GL_MAX_SAMPLES of this context
  // The canvas's multisampled framebuffer after draw_canvas — holding the canvas only where it was
  // drawn: where it changed, once the resolved copy holds the rest (resolve_regions.hpp).
  GLuint framebuffer() const;

  const Mesh& airplane() const;  // the built-in mesh (FrameDesc::mesh == nullptr)
  // Whether the last draw_canvas copied its backdrop back instead of drawing it (tests, benchmarks).
  bool backdrop_reused() const;
  // How many pixels the last end_frame() or resolve_into() resolved (tests, benchmarks).
  long long resolved_pixels() const;
  // How many tiles the last draw_canvas copied their backdrop into from a twin (tests, benchmarks).
  int backdrops_copied() const;

 private:
  bool resolves_directly() const;  // resolve_into: straight into its target (most of the canvas changed)
  void enter_tile(const FrameDesc& frame, int x, int y, const PixelRect& clip);  // viewport, scissor, view
  void draw_backdrop(const FrameDesc& frame);              // its grid (seen from above) and ghosts
  // Each tile's backdrop inside its `clips` (the canvas cleared to `background` before).
  void draw_backdrops(const CanvasBackdrop& backdrop, const std::vector<CanvasTile>& tiles,
                      const std::vector<std::vector<PixelRect>>& clips, glm::vec4 background);
  void draw_foreground(const FrameDesc& frame);            // the rest

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
