#version 330 core
// A large square at the floor height, from gl_VertexID (triangle strip of 4).
uniform vec3 u_floor_centre;
uniform float u_floor_half_size;
uniform mat4 u_view_projection;
out vec3 v_world;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  v_world = u_floor_centre + vec3(corner * u_floor_half_size, 0.0);
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
