#version 330 core
// Body shapes, objects and arrows: one mesh, one model matrix per draw.
// The fast level lights per vertex here (mesh.frag then only writes the colour).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_normal;
#ifdef PERISKIN_FAST
#include "lights.glsl"
uniform vec4 u_color;  // sRGB + alpha
out vec4 v_color;
#endif
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_view_projection * world;
#ifdef PERISKIN_FAST
  vec3 c = shade_diffuse(srgb_to_linear(u_color.rgb), normalize(v_normal));
  v_color = vec4(linear_to_srgb(tone_map(c)), u_color.a);
#endif
}
