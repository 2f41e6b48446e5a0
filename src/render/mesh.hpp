// A MeshData uploaded to the GPU: vertex array + vertex and index buffers (attribute locations:
// 0 position, 1 normal, 2 colour — the mesh shaders' layout). Needs a current GL context.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/gl_types.hpp"
#include "render/mesh_data.hpp"

namespace render {

class Mesh {
 public:
  explicit Mesh(const MeshData& data);
  void draw() const;  // binds its vertex array and draws all triangles
  std::size_t triangle_count() const { return static_cast<std::size_t>(index_count_) / 3; }
  const std::string& name() const { return name_; }
  // Unique per uploaded mesh in this process (a mesh uploaded later at the same address has another):
  // what the renderer's backdrop cache (backdrop_cache.hpp) remembers the ghosts' mesh by.
  std::uint64_t serial() const { return serial_; }
  // The axis-aligned box of its vertices (both zero for an empty mesh).
  glm::vec3 box_min() const { return box_min_; }
  glm::vec3 box_max() const { return box_max_; }
  // Points whose convex hull holds every vertex (bounding_points): what the screen bounds carry
  // through a body matrix — the box's corners reached far beyond a turned airplane's silhouette.
  const std::vector<glm::vec3>& hull_points() const { return hull_points_; }

 private:
  VertexArray vao_;
  Buffer vertices_;
  Buffer indices_;
  GLsizei index_count_ = 0;
  std::string name_;
  std::uint64_t serial_;
  glm::vec3 box_min_{0.0f}, box_max_{0.0f};
  std::vector<glm::vec3> hull_points_;
};

// The vertices' positions when there are few (at most kMaxHullPoints distinct ones); else the
// corners of the box of the vertices in each cell of a 4 × 4 × 4 grid over their box. Either way every
// vertex lies in the points' convex hull, so every triangle does too.
inline constexpr std::size_t kMaxHullPoints = 2048;
std::vector<glm::vec3> bounding_points(const std::vector<Vertex>& vertices);

}  // namespace render
