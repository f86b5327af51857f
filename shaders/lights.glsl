// Colour spaces and the scene's lights, for the fragment shaders (through
// common.glsl) and for the vertex-lit shaders of the fast quality level.
//
// Lighting is computed in linear light; colours in a SceneView are sRGB and
// the framebuffer stores sRGB (encoded here, so window and offscreen agree).
vec3 srgb_to_linear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}

vec3 linear_to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

// Linear up to 0.6, then a soft shoulder to 1: highlights on the white covers
// roll off instead of clipping, mid tones keep their colour.
vec3 tone_map(vec3 c) {
  vec3 over = max(c - 0.6, 0.0);
  return min(c, 0.6) + 0.4 * (1.0 - exp(-over / 0.4));
}

uniform vec3 u_eye;            // camera position, world
uniform vec3 u_key_dir;        // unit vector towards the key light
uniform vec3 u_key_color;
uniform vec3 u_fill_dir;       // unit vector towards the fill light (follows the camera)
uniform vec3 u_fill_color;
uniform vec3 u_sky_color;      // hemisphere ambient from above...
uniform vec3 u_ground_color;   // ...and from below

// Diffuse only, no shadow and no highlight: the fast level's lighting, evaluated
// per vertex (a smooth body reads well without highlights; they would alias).
vec3 shade_diffuse(vec3 albedo, vec3 n) {
  vec3 ambient = mix(u_ground_color, u_sky_color, 0.5 + 0.5 * n.z);
  return albedo * (ambient + u_key_color * max(dot(n, u_key_dir), 0.0) +
                   u_fill_color * max(dot(n, u_fill_dir), 0.0));
}
