// Shaded meshes: the body (any 3x3 linear map, not only rotations), ghosts and the overlay shapes.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;

uniform mat4 u_model;          // the linear map (plus a translation for overlay shapes)
uniform mat3 u_normal_matrix;  // sign(det) * cofactor(linear part): the inverse-transpose up to a
                               // positive scale, defined even when the map is singular
uniform mat4 u_view_proj;

// The ghosts draw the same mesh twice (depth.frag.glsl, then this lighting) with GL_EQUAL depth: the
// two programs must compute bit-identical positions.
invariant gl_Position;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_color = a_color;
  gl_Position = u_view_proj * world;
}
