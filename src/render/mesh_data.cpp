#include "render/mesh_data.hpp"

#include <algorithm>
#include <cmath>

namespace render {

void fit_unit_sphere(MeshData& mesh) {
  if (mesh.vertices.empty()) return;
  // Area-weighted centroid of the surface: for a closed shell of uniform density it is where the
  // shell's centre of mass lies, the natural pivot. Degenerate meshes fall back to the vertex mean.
  glm::dvec3 weighted(0.0);
  double area = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a = mesh.vertices[mesh.indices[t]].position;
    const glm::dvec3 b = mesh.vertices[mesh.indices[t + 1]].position;
    const glm::dvec3 c = mesh.vertices[mesh.indices[t + 2]].position;
    const double w = 0.5 * glm::length(glm::cross(b - a, c - a));
    weighted += w * (a + b + c) / 3.0;
    area += w;
  }
  glm::dvec3 centre(0.0);
  if (area > 0.0) {
    centre = weighted / area;
  } else {
    for (const Vertex& v : mesh.vertices) centre += glm::dvec3(v.position);
    centre /= static_cast<double>(mesh.vertices.size());
  }
  double radius = 0.0;
  for (const Vertex& v : mesh.vertices) radius = std::max(radius, glm::length(glm::dvec3(v.position) - centre));
  const double s = radius > 0.0 ? 1.0 / radius : 1.0;
  for (Vertex& v : mesh.vertices) v.position = glm::vec3((glm::dvec3(v.position) - centre) * s);
}

void compute_vertex_normals(MeshData& mesh) {
  std::vector<glm::dvec3> sum(mesh.vertices.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const glm::dvec3 a = mesh.vertices[i[0]].position, b = mesh.vertices[i[1]].position,
                     c = mesh.vertices[i[2]].position;
    const glm::dvec3 n = glm::cross(b - a, c - a);  // length = 2 × area: area weighting for free
    for (std::uint32_t k : i) sum[k] += n;
  }
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    const double len = glm::length(sum[k]);
    mesh.vertices[k].normal = len > 0.0 ? glm::vec3(sum[k] / len) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

}  // namespace render
