#version 330 core
#include "common.glsl"
// Translucent volume: faint where seen face-on, denser along the silhouette
// and the rim of the far cap, so the cone's shape reads without hiding the arm.
in vec3 v_world;
in vec3 v_normal;
in float v_cap;
in float v_rho;
in float v_t;
uniform vec4 u_color;  // sRGB + alpha
out vec4 frag_color;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(u_eye - v_world);
  float facing = abs(dot(n, v));
  float rim = pow(1.0 - facing, 2.0);
  float cap_edge = v_cap * smoothstep(0.86, 0.99, v_rho);
  float alpha = u_color.a * (0.3 + 1.5 * rim + 1.5 * cap_edge);
  alpha *= mix(0.6, 1.0, smoothstep(0.0, 0.35, v_t + v_cap));  // softer where it leaves the skin
  vec3 albedo = srgb_to_linear(u_color.rgb);
  vec3 ambient = mix(u_ground_color, u_sky_color, 0.5 + 0.5 * n.z);
  vec3 c = albedo * (0.55 + ambient + 0.35 * u_key_color * max(dot(n, u_key_dir), 0.0)) +
           albedo * (0.5 * rim + 0.8 * cap_edge);
  frag_color = vec4(linear_to_srgb(tone_map(c)), clamp(alpha, 0.0, 0.85));
}
