// Thick screen-space lines through shaders/line.*.glsl: collect segments, then draw them with
// one width in pixels, one instanced quad per segment. Vertices are world points plus an optional
// pixel offset (labels).
#pragma once

#include <glm/glm.hpp>

#include <vector>

#include "render/gl_types.hpp"
#include "render/shader.hpp"

namespace render {

struct LineVertex {
  glm::vec3 position;
  glm::vec2 offset_px;
  glm::vec4 color;
};

class LineBatch {
 public:
  LineBatch();
  void clear() { vertices_.clear(); }
  bool empty() const { return vertices_.empty(); }
  void segment(const LineVertex& a, const LineVertex& b) { vertices_.insert(vertices_.end(), {a, b}); }
  void segment(glm::vec3 a, glm::vec3 b, glm::vec4 color) { segment({a, {}, color}, {b, {}, color}); }
  // Uploads and draws the segments; `program` (line shaders) must be in use with u_view_proj and
  // u_viewport set.
  void draw(Program& program, float width_px);

 private:
  std::vector<LineVertex> vertices_;
  VertexArray vao_;
  Buffer corners_;  // the quad's four corners, shared by every segment
  Buffer vbo_;      // the segments' endpoints, one instance per pair
};

}  // namespace render
