// Thick lines (grid, axes, trails, labels), one instance per segment: the four vertices of an
// instance are the corners of a screen-space quad of u_width_px pixels around the segment (wide GL
// lines exist neither in a core profile nor in WebGL2, and WebGL2 has no geometry shaders). The
// quad is extended by half the width at both ends so polyline joints have no gaps. An endpoint is
// a world point plus an offset in pixels (labels keep their size on screen). The segment is
// clipped against the near plane first, so lines passing behind the eye stay sane.
layout(location = 0) in vec2 a_corner;  // x: 0 at end a, 1 at end b; y: +1 or -1, the side
layout(location = 1) in vec3 a_position_a;
layout(location = 2) in vec2 a_offset_px_a;
layout(location = 3) in vec4 a_color_a;
layout(location = 4) in vec3 a_position_b;
layout(location = 5) in vec2 a_offset_px_b;
layout(location = 6) in vec4 a_color_b;

uniform mat4 u_view_proj;
uniform vec2 u_viewport;  // pixels
uniform float u_width_px;

out vec4 f_color;

const float kNearW = 1e-3;

vec4 clip_point(vec3 position, vec2 offset_px) {
  vec4 clip = u_view_proj * vec4(position, 1.0);
  clip.xy += offset_px * 2.0 / u_viewport * clip.w;
  return clip;
}

void main() {
  vec4 a = clip_point(a_position_a, a_offset_px_a), b = clip_point(a_position_b, a_offset_px_b);
  vec4 ca = a_color_a, cb = a_color_b;
  if (a.w < kNearW && b.w < kNearW) {  // wholly behind the eye: a corner outside the clip volume
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    f_color = ca;
    return;
  }
  if (a.w < kNearW) { float t = (kNearW - a.w) / (b.w - a.w); a = mix(a, b, t); ca = mix(ca, cb, t); }
  if (b.w < kNearW) { float t = (kNearW - b.w) / (a.w - b.w); b = mix(b, a, t); cb = mix(cb, ca, t); }

  vec2 sa = a.xy / a.w * u_viewport * 0.5, sb = b.xy / b.w * u_viewport * 0.5;  // pixels
  vec2 d = sb - sa;
  float len = length(d);
  vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 side = vec2(-dir.y, dir.x) * (0.5 * u_width_px) * a_corner.y;
  vec2 ext = dir * (0.5 * u_width_px);
  vec2 to_clip = 2.0 / u_viewport;

  bool at_b = a_corner.x > 0.5;
  vec4 p = at_b ? b : a;
  vec2 s = at_b ? sb + ext : sa - ext;
  gl_Position = vec4(((s + side) * to_clip) * p.w, p.z, p.w);
  f_color = at_b ? cb : ca;
}
