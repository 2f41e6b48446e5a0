#include "render/line_batch.hpp"

#include <cstddef>

namespace render {

LineBatch::LineBatch() {
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  const auto attribute = [](GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                          reinterpret_cast<const void*>(offset));
  };
  attribute(0, 3, offsetof(LineVertex, position));
  attribute(1, 2, offsetof(LineVertex, offset_px));
  attribute(2, 4, offsetof(LineVertex, color));
  glBindVertexArray(0);
}

void LineBatch::draw(const Program& program, float width_px) {
  if (vertices_.empty()) return;
  program.set("u_width_px", width_px);
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(LineVertex)), vertices_.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices_.size()));
  glBindVertexArray(0);
}

}  // namespace render
