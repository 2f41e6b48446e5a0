#include "render/backdrop_cache.hpp"

#include <stdexcept>

#include "render/blit_rules.hpp"

namespace render {
namespace {

// Same size and sample count on both sides: a multisampled copy, sample for sample (GL 3.3 allows
// a blit between multisampled framebuffers only as such).
void copy_color(GLuint from, GLuint to, const PixelRect& r) {
  glDisable(GL_SCISSOR_TEST);  // a blit obeys the scissor
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void copy_color(GLuint from, GLuint to, int width, int height) { copy_color(from, to, PixelRect{0, 0, width, height}); }

}  // namespace

bool BackdropCache::restore(const CanvasBackdrop& backdrop, GLuint draw_framebuffer) const {
  if (!valid_ || !(backdrop == kept_)) return false;
  copy_color(fbo_.id(), draw_framebuffer, backdrop.width, backdrop.height);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer);
  return true;
}

bool BackdropCache::restore(const CanvasBackdrop& backdrop, GLuint draw_framebuffer,
                            const std::vector<PixelRect>& rects) const {
  if (!valid_ || !(backdrop == kept_)) return false;
  for (const PixelRect& r : rects) copy_color(fbo_.id(), draw_framebuffer, r);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer);
  return true;
}

void BackdropCache::offer(const CanvasBackdrop& backdrop, GLuint draw_framebuffer) {
  const bool still = backdrop == previous_;
  previous_ = backdrop;
  refused_ = refused_ || !gl::kCopiesSamples;  // (never tried where it is refused)
  if (!still || refused_) return;
  ensure_storage(backdrop.width, backdrop.height, backdrop.samples);
  while (glGetError() != GL_NO_ERROR) {
  }
  copy_color(draw_framebuffer, fbo_.id(), backdrop.width, backdrop.height);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer);
  // A refused copy copies nothing: restoring it would leave the last frame's pixels under this one.
  refused_ = glGetError() != GL_NO_ERROR;
  valid_ = !refused_;
  if (valid_) kept_ = backdrop;
}

void BackdropCache::ensure_storage(int width, int height, int samples) {
  if (width == width_ && height == height_ && samples == samples_) return;
  valid_ = false;
  fbo_ = Framebuffer();
  color_ = Renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, color_.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!complete) throw std::runtime_error("renderer: the backdrop cache's framebuffer is incomplete");
  width_ = width;
  height_ = height;
  samples_ = samples;
}

}  // namespace render
