#version 330 core
// The scene drawn at a lower resolution (fast level), blown up to the target
// with bilinear filtering (upscale.vert: where no panel covers it).
uniform sampler2D u_scene;
uniform vec2 u_target_size;  // pixels
out vec4 frag_color;
void main() { frag_color = vec4(texture(u_scene, gl_FragCoord.xy / u_target_size).rgb, 1.0); }
