#version 460
// The host's shadow pass: depth only, one light's layer at a time.
layout(location = 1) in vec3 inPosition;  // the host's layout: normal at 0, position at 1
layout(push_constant) uniform ShadowDraw { mat4 lightClipFromObject; };

void main() { gl_Position = lightClipFromObject * vec4(inPosition, 1.0); }
