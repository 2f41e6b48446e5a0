#version 330 core
// Thick lines (grid, axes, trails, labels). A vertex is a world point plus an offset in pixels
// (labels keep their size on screen); the geometry shader widens each segment into a quad.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_offset_px;
layout(location = 2) in vec4 a_color;

uniform mat4 u_view_proj;
uniform vec2 u_viewport;  // pixels

out vec4 g_color;

void main() {
  vec4 clip = u_view_proj * vec4(a_position, 1.0);
  clip.xy += a_offset_px * 2.0 / u_viewport * clip.w;
  gl_Position = clip;
  g_color = a_color;
}
