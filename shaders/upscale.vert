#version 330 core
// The parts of the target the low-resolution scene is blown up into: the
// rectangles no opaque panel covers, as triangles in normalised device coordinates.
layout(location = 0) in vec2 a_position;
void main() { gl_Position = vec4(a_position, 0.0, 1.0); }
