#version 330 core
// A receptive field: the cone template shaped into the truncated cone from
// `start` to `length` along the axis, with half angle atan(u_tan_half).
layout(location = 0) in vec3 a_position;  // wall: (cos a, sin a, t); far cap: (rho cos a, rho sin a, 1)
layout(location = 1) in vec3 a_normal;    // wall: (cos a, sin a, 0); cap: (0, 0, 1)
uniform vec3 u_apex;
uniform mat3 u_frame;      // columns: two unit vectors across the axis, then the axis
uniform float u_start;
uniform float u_length;
uniform float u_tan_half;
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_normal;
out float v_cap;           // 1 on the far cap
out float v_rho;           // cap: distance from the axis in cap radii; wall: 1
out float v_t;             // 0 at the near end, 1 at the far end
void main() {
  float d = mix(u_start, u_length, a_position.z);
  vec3 local = vec3(a_position.xy * d * u_tan_half, d);
  v_world = u_apex + u_frame * local;
  v_cap = a_normal.z > 0.5 ? 1.0 : 0.0;
  vec3 n_local = v_cap > 0.5 ? vec3(0.0, 0.0, 1.0) : normalize(vec3(a_normal.xy, -u_tan_half));
  v_normal = u_frame * n_local;
  v_rho = length(a_position.xy);
  v_t = a_position.z;
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
