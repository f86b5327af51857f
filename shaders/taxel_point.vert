#version 330 core
// Taxels at the fast level: one point sprite per taxel (instead of a disc of
// triangles laid on the skin), sized to the taxel's diameter on screen and lit
// per vertex. Taxels that face away from the camera are dropped here.
layout(location = 2) in vec3 i_position;   // per taxel, world
layout(location = 3) in vec3 i_normal;     // unit, outward
layout(location = 4) in vec4 i_color;      // sRGB + alpha
layout(location = 5) in float i_radius;    // m
#include "lights.glsl"
uniform mat4 u_view_projection;
uniform float u_lift;                      // m along the normal
uniform float u_pixels_per_metre;          // at one metre from the eye
uniform float u_outer;                     // the sprite's radius in taxel radii (rings: larger)
out vec4 v_color;                          // sRGB, lit
out float v_glow;                          // activation colours glow a little (as in taxel.frag)
void main() {
  vec3 n = i_normal;
  vec3 p = i_position + n * u_lift;
  vec3 to_eye = u_eye - p;
  float d = max(length(to_eye), 1e-4);
  float facing = dot(n, to_eye / d);
  // A sprite stands up from the skin towards the camera; drawn at its centre's depth
  // the cover around it would hide its lower half at grazing angles, so its depth is
  // taken one radius nearer the eye (along the view ray: the same pixel).
  vec3 q = p + to_eye / d * min(i_radius * u_outer, d * 0.5);
  gl_Position = facing > 0.05 ? u_view_projection * vec4(q, 1.0) : vec4(2.0, 2.0, 2.0, 1.0);
  // Seen at an angle a disc is an ellipse of cos(angle) its area: a round sprite of
  // that area reads as well.
  gl_PointSize = max(2.0 * i_radius * u_outer * u_pixels_per_metre / d * sqrt(facing), 1.0);
  vec3 albedo = srgb_to_linear(i_color.rgb);
  float saturation = max(max(i_color.r, i_color.g), i_color.b) - min(min(i_color.r, i_color.g), i_color.b);
  vec3 c = shade_diffuse(albedo, n) + albedo * 0.55 * saturation;
  v_color = vec4(linear_to_srgb(tone_map(c)), i_color.a);
  v_glow = saturation;
}
