#version 330 core
#ifdef PERISKIN_FAST
// Lit per vertex (mesh.vert): on a software rasteriser the per-pixel cost is
// what limits the frame rate, and this is the least a fragment can cost.
in vec4 v_color;
out vec4 frag_color;
void main() { frag_color = v_color; }
#else
#include "common.glsl"
in vec3 v_world;
in vec3 v_normal;
uniform vec4 u_color;  // sRGB + alpha
out vec4 frag_color;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;  // inner walls of translucent shapes
  vec3 c = shade(srgb_to_linear(u_color.rgb), n, v_world, 0.35, 40.0);
  frag_color = vec4(linear_to_srgb(tone_map(c)), u_color.a);
}
#endif
