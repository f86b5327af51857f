#version 330 core
#include "common.glsl"
out vec4 frag_color;
void main() { frag_color = vec4(background_at(gl_FragCoord.xy), 1.0); }
