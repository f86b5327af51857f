#version 330 core
// A round taxel (or its outline ring) cut from the point sprite.
in vec4 v_color;
in float v_glow;
uniform int u_ring;           // 1: the highlight outline, 0: the taxel disc
uniform float u_inner;        // rings: the inner edge in sprite radii
out vec4 frag_color;
void main() {
  float rho = length(gl_PointCoord - vec2(0.5)) * 2.0;  // 0 at the centre, 1 at the edge
  if (rho > 1.0 || (u_ring == 1 && rho < u_inner)) discard;
  // A darker rim makes every taxel read as a disc among its neighbours (the ring
  // is a flat, bright outline).
  float rim = u_ring == 1 ? 1.0 : mix(1.0, 0.55, smoothstep(0.7, 0.98, rho) * (1.0 - 0.5 * v_glow));
  frag_color = vec4(v_color.rgb * rim, v_color.a);
}
