#version 330 core
#include "common.glsl"
// The floor: lit and shadowed, with a 10 cm grid (every fifth line stronger)
// whose lines thin out with distance, fading into the background far away.
in vec3 v_world;
uniform vec3 u_floor_color;   // sRGB
uniform vec2 u_floor_fade;    // distances from the robot where the floor starts/ends fading
uniform vec3 u_floor_srgb;    // fast level: the lit floor, sRGB
uniform vec3 u_line_srgb;     // fast level: a grid line at full strength (albedo x 1.5), sRGB
out vec4 frag_color;

// 1 on a grid line of the given spacing, anti-aliased to about one pixel.
float grid_line(vec2 p, float spacing, float width_px) {
  vec2 coord = p / spacing;
  vec2 w = fwidth(coord);
  vec2 g = abs(fract(coord - 0.5) - 0.5) / max(w, vec2(1e-6));
  float line = 1.0 - clamp(min(g.x, g.y) - (width_px - 1.0) * 0.5, 0.0, 1.0);
  // Lines closer together than a few pixels would only make moire: let them go.
  float density = max(w.x, w.y);
  return line * (1.0 - smoothstep(0.15, 0.45, density));
}

void main() {
  float minor = grid_line(v_world.xy, 0.1, 1.0);
  float major = grid_line(v_world.xy, 0.5, 1.6);
  float line = max(minor * 0.45, major * 0.9);
#ifdef PERISKIN_FAST
  // No shadow: the lit floor and a full-strength line are two colours encoded once
  // per frame, and a pixel mixes them in sRGB.
  vec3 floor_srgb = mix(u_floor_srgb, u_line_srgb, line);
#else
  vec3 n = vec3(0.0, 0.0, 1.0);
  vec3 albedo = srgb_to_linear(u_floor_color);
  albedo = mix(albedo, albedo * 1.5, line);
  // A flat, matte floor: every light term but the shadow is the same across
  // it, so this is much cheaper than shade() over the most pixels of a frame.
  vec3 light = u_sky_color + u_key_color * max(u_key_dir.z, 0.0) * key_visibility(v_world, n) +
               u_fill_color * max(u_fill_dir.z, 0.0);
  vec3 c = albedo * light;
  vec3 floor_srgb = linear_to_srgb(tone_map(c));
#endif
  float d = length(v_world.xy);
  float keep = 1.0 - smoothstep(u_floor_fade.x, u_floor_fade.y, d);
  frag_color = vec4(mix(background_at(gl_FragCoord.xy), floor_srgb, keep), 1.0);
}
