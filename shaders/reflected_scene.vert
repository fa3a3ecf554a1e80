#version 460
#extension GL_GOOGLE_include_directive : require
// Pass 4, vertex stage: the reflected scene. Each vertex V is drawn where its
// reflection P (the solver's result) projects, with depth |PV| / depthRange
// (clip z = depth * w, so the depth after the divide is exactly that): the
// depth test then keeps, per pixel, the reflected surface nearest to the
// mirror. Only triangles whose three vertices converged reach this shader
// (reflection_compact.comp). Instances arrive through firstInstance = slot.
#include "shared/reflection_passes.h"
#include "shared/render_types.h"
#include "shared/solver_types.h"

layout(push_constant) uniform Push { ReflectionPush push; };
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_POSITIONS) readonly buffer Positions {
  vec4 positions[];
};
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_ATTRIBUTES) readonly buffer Attributes {
  VertexAttributes attributes[];
};
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_INSTANCES) readonly buffer Instances {
  InstanceData instances[];
};
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_RESULTS) readonly buffer Results {
  SolverResult results[];
};
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_REFLECTED) readonly buffer Reflected {
  ReflectedInstance reflected[];
};

layout(location = 0) out vec3 outVertex;     // V, world
layout(location = 1) out vec3 outNormal;     // at V, world
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec3 outReflection;  // P, world
layout(location = 4) flat out uint outInstance;

void main() {
  ReflectedInstance slot = reflected[gl_InstanceIndex];
  InstanceData instance = instances[slot.instance];
  uint vertex = uint(gl_VertexIndex);
  SolverResult result = results[slot.resultBase + (vertex - slot.firstVertex)];
  vec4 world = instance.objectToWorld * vec4(positions[vertex].xyz, 1.0);
  outVertex = world.xyz;
  outNormal = mat3(instance.normalToWorld) * attributes[vertex].normal.xyz;
  outUv = attributes[vertex].uv;
  outReflection = result.pointLength.xyz;
  outInstance = slot.instance;
  vec4 clip = push.viewProjection * vec4(result.pointLength.xyz, 1.0);
  clip.z = clamp(result.pointLength.w / push.depthRange, 0.0, 1.0) * clip.w;
  gl_Position = clip;
}
