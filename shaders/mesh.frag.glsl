// Lighting made for a projector: a key light from the viewer's upper left, a softer fill from the
// right, a sky/ground hemispheric ambient and a rim light on the silhouette. The lights follow
// the camera, so whatever side faces the audience is lit.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;

uniform vec3 u_eye;
uniform vec3 u_key_dir;    // towards the key light, world space
uniform vec3 u_fill_dir;   // towards the fill light
uniform vec4 u_tint;       // rgb mixed into the vertex colour by u_tint_amount; a = opacity
uniform float u_tint_amount;
uniform bool u_mirrored;   // det < 0: the map flips the winding, so flip gl_FrontFacing back
uniform bool u_ghost;      // translucent copy: more opaque towards the silhouette (an x-ray look
                           // that keeps the outline readable on a light background)

uniform bool u_blend_under;  // write the result already blended (src alpha) over u_under, opaque
uniform vec4 u_under;

out vec4 frag_color;

void main() {
  vec3 view = normalize(u_eye - v_world);
  vec3 n = v_normal;
  float len = length(n);
  // A singular map (rank <= 1) has no normal for some faces: light them as if facing the viewer.
  n = len > 1e-8 ? n / len : view;
  bool front = gl_FrontFacing != u_mirrored;
  if (!front) n = -n;  // two-sided: open meshes and inside faces are lit from the side we see

  vec3 base = mix(v_color, u_tint.rgb, u_tint_amount);
  float key = max(dot(n, u_key_dir), 0.0);
  float fill = max(dot(n, u_fill_dir), 0.0);
  float hemi = 0.5 + 0.5 * n.z;  // world up is +Z
  vec3 ambient = mix(vec3(0.30, 0.28, 0.27), vec3(0.50, 0.53, 0.58), hemi);
  vec3 half_vec = normalize(u_key_dir + view);
  // Powers by multiplication: the same values as pow(), without llvmpipe's exp2/log2 per fragment.
  float h = max(dot(n, half_vec), 0.0);
  float h4 = (h * h) * (h * h), h16 = (h4 * h4) * (h4 * h4);
  float spec = h16 * h16 * h16 * 0.25;  // h^48
  float r = 1.0 - max(dot(n, view), 0.0);
  float rim = r * r * r * 0.30;

  vec3 color = base * (ambient + 0.75 * key + 0.25 * fill) + vec3(spec + rim);
  float alpha = u_tint.a;
  if (u_ghost) {
    float edge = 1.0 - abs(dot(n, view));
    alpha = mix(alpha, 1.0, 0.7 * edge * edge);
    color *= 0.9;
  }
  color = min(color, vec3(1.0));
  // As glBlendFuncSeparate(SRC_ALPHA, ONE_MINUS_SRC_ALPHA, ONE, ONE_MINUS_SRC_ALPHA) over u_under.
  frag_color = u_blend_under ? vec4(mix(u_under.rgb, color, alpha), alpha + u_under.a * (1.0 - alpha))
                             : vec4(color, alpha);
}
