#version 330 core
// Taxels, instanced: a unit disc (or, for highlighted taxels, a ring) laid on
// the skin in the plane normal to the taxel's normal, lifted slightly along
// it so it never fights with the cover for depth.
layout(location = 0) in vec3 a_position;   // template disc/ring, xy in units of the radius
layout(location = 2) in vec3 i_position;   // per taxel, world
layout(location = 3) in vec3 i_normal;     // unit, outward
layout(location = 4) in vec4 i_color;      // sRGB + alpha
layout(location = 5) in float i_radius;    // m
uniform mat4 u_view_projection;
uniform float u_lift;                      // m along the normal
out vec3 v_world;
out vec3 v_normal;
out vec4 v_color;
out float v_rho;                           // distance from the centre, in radii
void main() {
  vec3 n = i_normal;
  vec3 helper = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 t = normalize(cross(n, helper));
  vec3 b = cross(n, t);
  v_world = i_position + n * u_lift + (t * a_position.x + b * a_position.y) * i_radius;
  v_normal = n;
  v_color = i_color;
  v_rho = length(a_position.xy);
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
