#version 460
// Writes value(i) = i * scale + offset into a storage buffer: the GPU layer's
// known-answer compute test.
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) writeonly buffer Values { uint values[]; };
layout(push_constant) uniform Params { uint count; uint scale; uint offset; } params;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < params.count) values[i] = i * params.scale + params.offset;
}
