#include "render/shapes.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace render::shapes {
namespace {

constexpr glm::vec3 kWhite(1.0f);

std::uint32_t add(MeshData& m, glm::vec3 p, glm::vec3 n) {
  m.vertices.push_back({p, glm::normalize(n), kWhite});
  return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

void quad(MeshData& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

// A flat disc at height z facing `up` (+1) or down (-1).
void disc(MeshData& m, float z, float up, int sides) {
  const std::uint32_t centre = add(m, {0, 0, z}, {0, 0, up});
  for (int k = 0; k < sides; ++k) {
    const float a0 = glm::two_pi<float>() * k / sides, a1 = glm::two_pi<float>() * (k + 1) / sides;
    const std::uint32_t p = add(m, {std::cos(a0), std::sin(a0), z}, {0, 0, up});
    const std::uint32_t q = add(m, {std::cos(a1), std::sin(a1), z}, {0, 0, up});
    if (up > 0) m.indices.insert(m.indices.end(), {centre, p, q});
    else m.indices.insert(m.indices.end(), {centre, q, p});
  }
}

}  // namespace

MeshData torus(float tube, int segments, int sides) {
  MeshData m;
  m.name = "torus";
  for (int i = 0; i <= segments; ++i) {
    const float u = glm::two_pi<float>() * i / segments;
    const glm::vec3 radial(std::cos(u), std::sin(u), 0.0f);
    for (int j = 0; j <= sides; ++j) {
      const float v = glm::two_pi<float>() * j / sides;
      const glm::vec3 n = std::cos(v) * radial + std::sin(v) * glm::vec3(0, 0, 1);
      add(m, radial + tube * n, n);
    }
  }
  const auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * (sides + 1) + j); };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) quad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return m;
}

MeshData cylinder(int sides) {
  MeshData m;
  m.name = "cylinder";
  for (int k = 0; k <= sides; ++k) {
    const float a = glm::two_pi<float>() * k / sides;
    const glm::vec3 n(std::cos(a), std::sin(a), 0.0f);
    add(m, n, n);
    add(m, n + glm::vec3(0, 0, 1), n);
  }
  for (int k = 0; k < sides; ++k) {
    const auto b = static_cast<std::uint32_t>(2 * k);
    quad(m, b, b + 2, b + 3, b + 1);
  }
  disc(m, 0.0f, -1.0f, sides);
  disc(m, 1.0f, 1.0f, sides);
  return m;
}

MeshData cone(int sides) {
  MeshData m;
  m.name = "cone";
  const float slope = 1.0f / std::sqrt(2.0f);  // normal of a 45° cone side (radius 1, height 1)
  for (int k = 0; k < sides; ++k) {
    const float a0 = glm::two_pi<float>() * k / sides, a1 = glm::two_pi<float>() * (k + 1) / sides;
    const float am = 0.5f * (a0 + a1);
    const std::uint32_t p = add(m, {std::cos(a0), std::sin(a0), 0}, {std::cos(a0) * slope, std::sin(a0) * slope, slope});
    const std::uint32_t q = add(m, {std::cos(a1), std::sin(a1), 0}, {std::cos(a1) * slope, std::sin(a1) * slope, slope});
    const std::uint32_t apex = add(m, {0, 0, 1}, {std::cos(am) * slope, std::sin(am) * slope, slope});
    m.indices.insert(m.indices.end(), {p, q, apex});
  }
  disc(m, 0.0f, -1.0f, sides);
  return m;
}

MeshData sphere(int rings, int segments) {
  MeshData m;
  m.name = "sphere";
  for (int i = 0; i <= rings; ++i) {
    const float theta = glm::pi<float>() * i / rings;
    for (int j = 0; j <= segments; ++j) {
      const float phi = glm::two_pi<float>() * j / segments;
      const glm::vec3 p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      m.vertices.push_back({p, p, kWhite});
    }
  }
  const auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) quad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return m;
}

}  // namespace render::shapes
