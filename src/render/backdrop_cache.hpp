// The part of a canvas that does not move while a view plays — each tile's background, ground grid
// and key ghosts — kept as multisampled colour and copied back instead of being drawn again.
//
// Why: on llvmpipe every multisampled fragment is paid per sample, and the interpolation race's
// eight key ghosts (a depth pass and a blended colour pass each) and four grids were ~40 % of its
// 3D view, although only the four bodies move while t plays. A copy of the canvas's samples costs
// about what its clear did.
//
// The renderer draws a canvas in two layers (renderer.hpp): the backdrop, then everything else over
// it in the nearer half of the depth range. So the backdrop's colour is all there is to keep: a
// still backdrop is copied in (and the depth cleared), a changed one drawn. It is kept only once it
// was the same two frames running, so a view whose ghosts move every frame (the integration race)
// pays no copy for nothing. A driver that refuses the multisampled copy (GL allows it only between
// equal sample counts and formats, which these are) turns the cache off: every backdrop is drawn.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/frame.hpp"
#include "render/gl_types.hpp"
#include "render/screen_bounds.hpp"

namespace render {

// Everything the backdrop's pixels depend on (exact comparison: any change is drawn).
struct TileBackdrop {
  int x = 0, y = 0, width = 0, height = 0;
  glm::vec4 background{0.0f};
  Camera camera;
  bool grid = false;
  float ui_scale = 1.0f;  // the grid's line width
  std::vector<Ghost> ghosts;
  std::uint64_t ghost_mesh = 0;  // Mesh::serial() of the mesh the ghosts copy (0: no ghosts)
  bool operator==(const TileBackdrop&) const = default;
};

struct CanvasBackdrop {
  int width = 0, height = 0, samples = 0;
  glm::vec4 background{0.0f};
  std::vector<TileBackdrop> tiles;
  bool operator==(const CanvasBackdrop&) const = default;
};

class BackdropCache {
 public:
  // Copies the kept backdrop into the colour of `draw_framebuffer` if it is `backdrop`'s; false
  // if it is not kept (then draw it, and offer() it).
  bool restore(const CanvasBackdrop& backdrop, GLuint draw_framebuffer) const;
  // The same, only the pixels inside `rects` (a canvas drawn only there: renderer.cpp).
  bool restore(const CanvasBackdrop& backdrop, GLuint draw_framebuffer, const std::vector<PixelRect>& rects) const;
  // After drawing `backdrop` into `draw_framebuffer` (its depth cleared or not): keeps its colour
  // if the previous offer was the same backdrop.
  void offer(const CanvasBackdrop& backdrop, GLuint draw_framebuffer);
  // Whether offer(backdrop) would keep it: the same backdrop as the frame before's.
  bool would_keep(const CanvasBackdrop& backdrop) const { return !refused_ && backdrop == previous_; }
  // A backdrop drawn only in part, so not kept: remembered as this frame's, as offer() does.
  void pass(const CanvasBackdrop& backdrop) { previous_ = backdrop; }

 private:
  void ensure_storage(int width, int height, int samples);

  CanvasBackdrop kept_, previous_;
  bool valid_ = false;
  bool refused_ = false;  // the driver refused the copy: keep nothing
  Renderbuffer color_;
  Framebuffer fbo_;
  int width_ = 0, height_ = 0, samples_ = -1;
};

}  // namespace render
