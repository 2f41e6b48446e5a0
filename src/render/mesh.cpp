#include "render/mesh.hpp"

#include <atomic>
#include <cstddef>

namespace render {

namespace {
std::atomic<std::uint64_t> g_next_serial{1};
}

Mesh::Mesh(const MeshData& data)
    : index_count_(static_cast<GLsizei>(data.indices.size())), name_(data.name), serial_(g_next_serial++) {
  if (!data.vertices.empty()) box_min_ = box_max_ = data.vertices.front().position;
  for (const Vertex& v : data.vertices) {
    box_min_ = glm::min(box_min_, v.position);
    box_max_ = glm::max(box_max_, v.position);
  }
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(Vertex)),
               data.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
               data.indices.data(), GL_STATIC_DRAW);
  const auto attribute = [](GLuint location, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offset));
  };
  attribute(0, offsetof(Vertex, position));
  attribute(1, offsetof(Vertex, normal));
  attribute(2, offsetof(Vertex, color));
  glBindVertexArray(0);
}

void Mesh::draw() const {
  glBindVertexArray(vao_.id());
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace render
