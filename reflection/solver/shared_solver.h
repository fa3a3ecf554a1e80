#pragma once
// The shared GLSL/C++ solver (shaders/shared/solver.h) compiled as C++: the
// cube map is the trailing argument of every function that may evaluate the
// reflector (null for analytic reflectors), read through sampleCubeMap.
// Internal to reflection/solver; callers use cpu_solver.h.
#include "reflection/solver/reflector_cube_map.h"
#include "shared/compat.h"

namespace spec::gpu_shared {
inline glm::vec4 sampleReflectorCube(glm::vec3 d, const reflection::ReflectorCubeMap* cube) {
  return cube ? reflection::sampleCubeMap(*cube, d) : glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
}
}  // namespace spec::gpu_shared

#define SPEC_REFLECTOR_PARAM , const ::spec::reflection::ReflectorCubeMap* reflectorCube
#define SPEC_REFLECTOR_ARG , reflectorCube
#include "shared/solver.h"
#include "shared/solver_second.h"
