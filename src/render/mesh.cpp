#include "render/mesh.hpp"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <map>
#include <tuple>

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
  hull_points_ = bounding_points(data.vertices);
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

std::vector<glm::vec3> bounding_points(const std::vector<Vertex>& vertices) {
  const auto less = [](const glm::vec3& a, const glm::vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
  std::vector<glm::vec3> points;
  for (const Vertex& v : vertices) points.push_back(v.position);
  std::sort(points.begin(), points.end(), less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() <= kMaxHullPoints) return points;
  // Many: the vertices' boxes per cell of an 8 × 8 × 8 grid (at most 4096 corners, fewer where empty).
  constexpr int kCells = 8;
  glm::vec3 lo = points.front(), hi = points.front();
  for (const glm::vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 cell = glm::max((hi - lo) / static_cast<float>(kCells), glm::vec3(1e-30f));
  std::map<std::tuple<int, int, int>, std::pair<glm::vec3, glm::vec3>> boxes;
  for (const glm::vec3& p : points) {
    const glm::ivec3 c = glm::clamp(glm::ivec3((p - lo) / cell), glm::ivec3(0), glm::ivec3(kCells - 1));
    const auto [it, fresh] = boxes.try_emplace({c.x, c.y, c.z}, p, p);
    if (!fresh) it->second = {glm::min(it->second.first, p), glm::max(it->second.second, p)};
  }
  std::vector<glm::vec3> corners;
  for (const auto& [key, box] : boxes)
    for (int k = 0; k < 8; ++k)
      corners.push_back({k & 1 ? box.second.x : box.first.x, k & 2 ? box.second.y : box.first.y,
                         k & 4 ? box.second.z : box.first.z});
  return corners;
}

}  // namespace render
