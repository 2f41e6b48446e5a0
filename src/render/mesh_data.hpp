// CPU-side triangle meshes: what the OBJ loader and the shape generators produce and the GPU
// Mesh (render/mesh.hpp) uploads. Indexed triangles, one colour per vertex.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace render {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;  // unit length, pointing out of the surface
  glm::vec3 color;   // linear RGB in [0, 1]
};

struct MeshData {
  std::string name;              // e.g. the file name, for messages
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // 3 per triangle, counter-clockwise seen from outside
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Moves the mesh so the area-weighted centroid of its surface is at the origin (the point a body
// turns about), then scales it uniformly so the farthest vertex lies on the unit sphere.
// A mesh with no extent (all vertices equal) is only moved.
void fit_unit_sphere(MeshData& mesh);

// Area-weighted smooth vertex normals from the triangles (for meshes that come without normals).
void compute_vertex_normals(MeshData& mesh);

}  // namespace render
