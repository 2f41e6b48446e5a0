// Small RAII owners for OpenGL objects: each creates its object in the constructor (a GL context
// must be current, glad loaded), deletes it in the destructor, is move-only, and exposes id().
// A moved-from object holds 0 and deletes nothing.
#pragma once

#include "render/gl.hpp"

#include <utility>

namespace render {

template <class Traits>
class GlObject {
 public:
  GlObject() : id_(Traits::create()) {}
  ~GlObject() { reset(); }
  GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  void reset() {
    if (id_ != 0) Traits::destroy(id_);
    id_ = 0;
  }
  GLuint id_;
};

namespace gl_traits {
struct Buffer {
  static GLuint create() { GLuint id = 0; glGenBuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArray {
  static GLuint create() { GLuint id = 0; glGenVertexArrays(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct Texture {
  static GLuint create() { GLuint id = 0; glGenTextures(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct Renderbuffer {
  static GLuint create() { GLuint id = 0; glGenRenderbuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct Framebuffer {
  static GLuint create() { GLuint id = 0; glGenFramebuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
}  // namespace gl_traits

using Buffer = GlObject<gl_traits::Buffer>;
using VertexArray = GlObject<gl_traits::VertexArray>;
using Texture = GlObject<gl_traits::Texture>;
using Renderbuffer = GlObject<gl_traits::Renderbuffer>;
using Framebuffer = GlObject<gl_traits::Framebuffer>;

}  // namespace render
