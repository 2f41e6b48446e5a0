#include "render/mesh.hpp"

#include <algorithm>
#include <atomic>
#include <cstddef>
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
  // Many: the corners of the vertices' box in each cell of a 4 × 4 × 4 grid (at most 512, fewer
  // than the points). The cell is found in double: huge coordinates must not overflow an int.
  constexpr int kCells = 4;
  glm::dvec3 lo(points.front()), hi(points.front());
  for (const glm::vec3& p : points) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  const glm::dvec3 extent = glm::max(hi - lo, glm::dvec3(1e-300));
  std::vector<std::pair<glm::vec3, glm::vec3>> boxes(kCells * kCells * kCells, {points.front(), points.front()});
  std::vector<char> used(boxes.size(), 0);
  for (const glm::vec3& p : points) {
    const glm::ivec3 c = glm::clamp(glm::ivec3((glm::dvec3(p) - lo) / extent * static_cast<double>(kCells)),
                                    glm::ivec3(0), glm::ivec3(kCells - 1));
    const std::size_t i = static_cast<std::size_t>((c.z * kCells + c.y) * kCells + c.x);
    auto& [bmin, bmax] = boxes[i];
    if (!used[i]) bmin = bmax = p;
    bmin = glm::min(bmin, p);
    bmax = glm::max(bmax, p);
    used[i] = 1;
  }
  std::vector<glm::vec3> corners;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (used[i])
      for (int k = 0; k < 8; ++k)
        corners.push_back({k & 1 ? boxes[i].second.x : boxes[i].first.x, k & 2 ? boxes[i].second.y : boxes[i].first.y,
                           k & 4 ? boxes[i].second.z : boxes[i].first.z});
  std::sort(corners.begin(), corners.end(), less);
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  return corners;
}

}  // namespace render
