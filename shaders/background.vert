#version 330 core
// A full-screen triangle from gl_VertexID (no vertex buffer). The fast level
// draws it after the opaque geometry, at the far plane with the depth test on,
// so only the pixels nothing covers pay for it.
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
#ifdef PERISKIN_FAST
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
#else
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
#endif
}
