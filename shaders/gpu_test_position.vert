#version 460
// The GPU layer's graphics pipeline test: clip-space positions straight from a
// vertex buffer (exercises the vertex input description).
layout(location = 0) in vec3 position;

void main() { gl_Position = vec4(position, 1.0); }
