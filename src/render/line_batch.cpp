#include "render/line_batch.hpp"

#include <cstddef>

namespace render {
namespace {

// The quad's corners in line.vert.glsl's terms (x: end a or b, y: side), in triangle-strip order.
constexpr float kCorners[4][2] = {{0, 1}, {0, -1}, {1, 1}, {1, -1}};

// Binds one endpoint of each segment: the vertices are stored in pairs (a, b), so a segment is
// 2 * sizeof(LineVertex) apart and the endpoint `end` starts `end` vertices in.
void endpoint_attributes(GLuint first_location, std::size_t end) {
  const auto attribute = [&](GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, 2 * sizeof(LineVertex),
                          reinterpret_cast<const void*>(end * sizeof(LineVertex) + offset));
    glVertexAttribDivisor(location, 1);  // per segment (instance), not per corner
  };
  attribute(first_location, 3, offsetof(LineVertex, position));
  attribute(first_location + 1, 2, offsetof(LineVertex, offset_px));
  attribute(first_location + 2, 4, offsetof(LineVertex, color));
}

}  // namespace

LineBatch::LineBatch() {
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, corners_.id());
  glBufferData(GL_ARRAY_BUFFER, sizeof(kCorners), kCorners, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  endpoint_attributes(1, 0);
  endpoint_attributes(4, 1);
  glBindVertexArray(0);
}

void LineBatch::draw(Program& program, float width_px) {
  if (vertices_.empty()) return;
  program.set("u_width_px", width_px);
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(LineVertex)), vertices_.data(),
               GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(vertices_.size() / 2));
  glBindVertexArray(0);
}

}  // namespace render
