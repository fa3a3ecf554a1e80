#version 460
// The GPU layer's graphics pipeline test: one flat colour from push constants.
layout(push_constant) uniform Params { vec4 color; } params;
layout(location = 0) out vec4 outColor;

void main() { outColor = params.color; }
