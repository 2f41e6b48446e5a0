#version 330 core
// Widens a line segment into a screen-space quad of u_width_px pixels (wide GL lines do not exist
// in a core profile), extended by half the width at both ends so polyline joints have no gaps.
// Segments are clipped against the near plane first, so lines passing behind the eye stay sane.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport;
uniform float u_width_px;

in vec4 g_color[];
out vec4 f_color;

const float kNearW = 1e-3;

void main() {
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  vec4 ca = g_color[0], cb = g_color[1];
  if (a.w < kNearW && b.w < kNearW) return;
  if (a.w < kNearW) { float t = (kNearW - a.w) / (b.w - a.w); a = mix(a, b, t); ca = mix(ca, cb, t); }
  if (b.w < kNearW) { float t = (kNearW - b.w) / (a.w - b.w); b = mix(b, a, t); cb = mix(cb, ca, t); }

  vec2 sa = a.xy / a.w * u_viewport * 0.5, sb = b.xy / b.w * u_viewport * 0.5;  // pixels
  vec2 d = sb - sa;
  float len = length(d);
  vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 side = vec2(-dir.y, dir.x) * (0.5 * u_width_px);
  vec2 ext = dir * (0.5 * u_width_px);
  vec2 to_clip = 2.0 / u_viewport;

  f_color = ca;
  gl_Position = vec4(((sa - ext + side) * to_clip) * a.w, a.z, a.w); EmitVertex();
  gl_Position = vec4(((sa - ext - side) * to_clip) * a.w, a.z, a.w); EmitVertex();
  f_color = cb;
  gl_Position = vec4(((sb + ext + side) * to_clip) * b.w, b.z, b.w); EmitVertex();
  gl_Position = vec4(((sb + ext - side) * to_clip) * b.w, b.z, b.w); EmitVertex();
  EndPrimitive();
}
