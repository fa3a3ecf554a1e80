#ifndef SPECULAR_SHARED_COMPAT_H
#define SPECULAR_SHARED_COMPAT_H
// Lets one header be both GLSL and C++: in C++ the GLSL vector types and
// functions come from GLM, whose names match GLSL's. Shared code writes float
// literals with an f suffix (valid GLSL 4.60) and uses no out/inout parameters.
#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
#define SPEC_SHARED_BEGIN namespace spec::gpu_shared { using namespace glm; using uint = uint32_t;
#define SPEC_SHARED_END }
#define SPEC_FN inline
#else
#define SPEC_SHARED_BEGIN
#define SPEC_SHARED_END
#define SPEC_FN
#endif
#endif
