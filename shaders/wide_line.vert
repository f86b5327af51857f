#version 330 core
// Lines wider than a pixel (RenderOptions::line_width): each segment is a quad
// of six vertices, offset across the segment in screen space, because core
// profiles may draw GL_LINES one pixel wide only.
layout(location = 0) in vec3 a_position;  // this end
layout(location = 1) in vec4 a_color;     // sRGB + alpha
layout(location = 2) in vec3 a_other;     // the other end
layout(location = 3) in float a_side;     // +1 or -1: which edge of the quad
uniform mat4 u_view_projection;
uniform vec2 u_viewport;                  // pixels
uniform float u_width;                    // pixels
out vec4 v_color;
void main() {
  vec4 a = u_view_projection * vec4(a_position, 1.0);
  vec4 b = u_view_projection * vec4(a_other, 1.0);
  vec2 sa = a.xy / max(a.w, 1e-6) * u_viewport;
  vec2 sb = b.xy / max(b.w, 1e-6) * u_viewport;
  vec2 d = sb - sa;
  vec2 dir = dot(d, d) > 1e-12 ? normalize(d) : vec2(1.0, 0.0);
  vec2 across = vec2(-dir.y, dir.x);
  a.xy += across * a_side * u_width / u_viewport * a.w;
  gl_Position = a;
  v_color = a_color;
}
