// Shared by the lit fragment shaders: colour spaces and lights (lights.glsl),
// the key light's shadow map, and the background gradient the floor fades into.
#include "lights.glsl"

uniform sampler2DShadow u_shadow_map;
uniform mat4 u_shadow_matrix;  // world -> shadow map [0,1]^3
uniform float u_shadow_texel;  // one shadow-map texel in texture units
uniform float u_shadow_offset; // one shadow-map texel in metres (normal offset)
uniform int u_shadows;         // 0: no shadow map this frame

// 1 = fully lit by the key light, 0 = in its shadow. Four taps, each a
// hardware-filtered 2x2 comparison: a soft 4x4-texel penumbra for the price
// of four lookups (shadow taps dominate the frame time on llvmpipe).
float key_visibility(vec3 world_pos, vec3 n) {
#ifdef PERISKIN_FAST
  return 1.0;  // the fast level has no shadow map
#else
  if (u_shadows == 0) return 1.0;
  float slope = 1.0 - clamp(dot(n, u_key_dir), 0.0, 1.0);
  vec4 s = u_shadow_matrix * vec4(world_pos + n * u_shadow_offset * (1.0 + 2.0 * slope), 1.0);
  vec3 c = s.xyz / s.w;
  if (c.x <= 0.0 || c.x >= 1.0 || c.y <= 0.0 || c.y >= 1.0 || c.z >= 1.0) return 1.0;
  float d = u_shadow_texel * 1.5;
  float sum = texture(u_shadow_map, vec3(c.xy + vec2(-d, -d), c.z)) +
              texture(u_shadow_map, vec3(c.xy + vec2(d, -d), c.z)) +
              texture(u_shadow_map, vec3(c.xy + vec2(-d, d), c.z)) +
              texture(u_shadow_map, vec3(c.xy + vec2(d, d), c.z));
  return sum * 0.25;
#endif
}

// Linear radiance of a surface of linear `albedo` with unit normal `n`.
vec3 shade(vec3 albedo, vec3 n, vec3 world_pos, float specular, float shininess) {
  vec3 v = normalize(u_eye - world_pos);
  vec3 ambient = mix(u_ground_color, u_sky_color, 0.5 + 0.5 * n.z);
  float key = max(dot(n, u_key_dir), 0.0);
  float lit = key > 0.0 ? key_visibility(world_pos, n) : 0.0;
  float fill = max(dot(n, u_fill_dir), 0.0);
  vec3 h_key = normalize(u_key_dir + v);
  vec3 h_fill = normalize(u_fill_dir + v);
  float norm = (shininess + 8.0) / (8.0 * 3.14159265);  // keeps highlights mild at any shininess
  float spec_key = specular * norm * pow(max(dot(n, h_key), 0.0), shininess) * key;
  float spec_fill = specular * norm * pow(max(dot(n, h_fill), 0.0), shininess) * fill;
  return albedo * (ambient + u_key_color * key * lit + u_fill_color * fill) +
         u_key_color * spec_key * lit + u_fill_color * spec_fill * 0.5;
}

// The background gradient at a pixel row (sRGB), shared with the floor's fade.
uniform vec3 u_background_top;
uniform vec3 u_background_bottom;
uniform vec2 u_viewport;       // width, height in pixels

vec3 background_at(vec2 frag) {
  float t = clamp(frag.y / max(u_viewport.y, 1.0), 0.0, 1.0);
  return mix(u_background_bottom, u_background_top, smoothstep(0.0, 1.0, t));
}
