#version 330 core
#include "common.glsl"
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
in float v_rho;
uniform int u_ring;           // 1: the highlight outline (v_color: the ring's colour), 0: the taxel disc
out vec4 frag_color;
void main() {
  vec3 n = normalize(v_normal);
  if (u_ring == 1) {
    // A bright, mostly self-lit outline, readable on any skin colour.
    vec3 ring = srgb_to_linear(v_color.rgb);
    vec3 c = ring * 0.65 + shade(ring, n, v_world, 0.2, 24.0) * 0.45;
    frag_color = vec4(linear_to_srgb(tone_map(c)), 1.0);
    return;
  }
  vec3 albedo = srgb_to_linear(v_color.rgb);
  // A darker rim makes every taxel read as a disc, even among its neighbours.
  albedo *= mix(1.0, 0.45, smoothstep(0.68, 0.96, v_rho));
  vec3 c = shade(albedo, n, v_world, 0.45, 48.0);
  // Activation colours (saturated: green, red) glow a little so they read
  // in shadow too; idle grey does not.
  float saturation = max(max(v_color.r, v_color.g), v_color.b) - min(min(v_color.r, v_color.g), v_color.b);
  c += albedo * 0.55 * saturation;
  frag_color = vec4(linear_to_srgb(tone_map(c)), v_color.a);
}
