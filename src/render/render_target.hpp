// The frame's framebuffers: a multisampled one to draw into (colour RGBA8 + depth/stencil) and a
// single-sampled one it resolves into, which is what is read back or presented.
#pragma once

#include "render/gl_types.hpp"

namespace render {

class RenderTarget {
 public:
  // (Re)creates the buffers if the size or sample count changed. `samples` is clamped to
  // GL_MAX_SAMPLES; 0 or 1 draws single-sampled.
  // Returns whether it did (the buffers' contents are then undefined).
  bool ensure(int width, int height, int samples);
  void bind_for_drawing();
  void resolve(int x0, int y0, int x1, int y1);  // multisampled → single-sampled, [x0, x1) × [y0, y1)
  GLuint draw_framebuffer() const { return draw_fbo_.id(); }
  GLuint resolved_framebuffer() const { return resolved_fbo_.id(); }
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

  static int max_samples();

 private:
  Framebuffer draw_fbo_, resolved_fbo_;
  Renderbuffer draw_color_, draw_depth_, resolved_color_;
  int width_ = 0, height_ = 0, samples_ = -1;
};

}  // namespace render
