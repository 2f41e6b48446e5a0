#include "render/render_target.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace render {
namespace {

void check_complete(GLuint fbo, const char* which) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string("renderer: the ") + which + " framebuffer is incomplete (status 0x" +
                             std::to_string(status) + ")");
}

}  // namespace

int RenderTarget::max_samples() {
  GLint n = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &n);
  return n;
}

bool RenderTarget::ensure(int width, int height, int samples) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("renderer: frame size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  samples = samples <= 1 ? 0 : std::min(samples, max_samples());
  if (width == width_ && height == height_ && samples == samples_) return false;
  // Fresh objects: storage of a renderbuffer attached to a framebuffer is best not respecified.
  draw_fbo_ = Framebuffer();
  resolved_fbo_ = Framebuffer();
  draw_color_ = Renderbuffer();
  draw_depth_ = Renderbuffer();
  resolved_color_ = Renderbuffer();

  glBindRenderbuffer(GL_RENDERBUFFER, draw_color_.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, draw_depth_.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, resolved_color_.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);

  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, draw_color_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, draw_depth_.id());
  check_complete(draw_fbo_.id(), "drawing");
  glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_color_.id());
  check_complete(resolved_fbo_.id(), "resolve");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  width_ = width;
  height_ = height;
  samples_ = samples;
  return true;
}

void RenderTarget::bind_for_drawing() {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.id());
  glViewport(0, 0, width_, height_);
}

void RenderTarget::resolve(int x0, int y0, int x1, int y1) {
  glDisable(GL_SCISSOR_TEST);  // a blit obeys the scissor
  glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_fbo_.id());
  glBlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace render
