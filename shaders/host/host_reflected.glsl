// The reflected scene's vertex outputs, shared by host_reflected.vert (a mesh
// vertex) and host_reflected_edges.vert (a point inside a triangle): V drawn
// where its reflection P projects, with depth L / (L + depthScale), L = |PV|:
// monotonic in L, so the depth test keeps the reflected surface nearest to the
// mirror, with no scene bounds needed. GLSL only; include after
// shared/host_api.h and the push constant.
#ifndef SPECULAR_HOST_REFLECTED_GLSL
#define SPECULAR_HOST_REFLECTED_GLSL

layout(location = 0) out vec3 outVertex;      // V, world
layout(location = 1) out vec3 outNormal;      // at V, world
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec3 outReflection;  // P, world
layout(location = 4) flat out uint outInstance;

void emitReflected(uint instance, vec3 vertex, vec3 normal, vec2 uv, vec4 pointLength) {
  outVertex = vertex;
  outNormal = normal;
  outUv = uv;
  outReflection = pointLength.xyz;
  outInstance = instance;
  vec4 clip = push.viewProjection * vec4(pointLength.xyz, 1.0);
  float length = max(pointLength.w, 0.0);
  clip.z = (length / (length + push.depthScale)) * clip.w;
  gl_Position = clip;
}

#endif
