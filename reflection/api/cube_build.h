#pragma once
// A mesh reflector's cube map of r(d) and grad r(d), built on the GPU from the
// host's buffers (shaders/host/host_cube_raster.*) into a command buffer the
// host submits, and the CPU check that the mesh is star-shaped around O at a
// coarse set of directions (rays through a BVH of its CPU copy). Internal
// to reflection/api.
#include <cstdint>

#include <glm/glm.hpp>
#include "engine/gpu/vulkan_api.h"

#include "reflection/api/api_state.h"
#include "reflection/api/reflector_patches.h"

namespace spec::reflection::api {

// Throws ApiError NOT_STAR_SHAPED naming the first direction (of 6 x 8 x 8,
// texel centres of an 8-texel cube) whose ray from `origin` misses the mesh or
// meets it twice; INVALID_ARGUMENT for missing or out-of-range CPU data.
// Returns the largest distance from `origin` to a vertex.
float checkStarShaped(const SpecularReflectorShapeDesc& desc, const SpecularMeshDesc& mesh,
                      const glm::vec3& origin);

// Creates the cube (RGBA32F, COLOR_ATTACHMENT + SAMPLED) and its sampler and
// records its build into `cmd`: the mesh rasterised into each face from O
// (shaders/host/host_cube_raster.*), leaving the cube in
// SHADER_READ_ONLY_OPTIMAL for the solver's COMPUTE_SHADER sampled reads.
// `meshRadius`: the largest distance from O to a vertex (checkStarShaped's).
// What the build uses goes to context.pendingReleases. With `patches`, also
// creates and writes their patch cube (left in GENERAL for the patch passes'
// storage reads).
void recordCubeBuild(SpecularContext_T& context, VkCommandBuffer cmd, const SpecularMesh_T& mesh,
                     const glm::vec3& origin, uint32_t faceSize, float meshRadius,
                     GpuReflectorCubeMap& cube, ReflectorPatches* patches);

}  // namespace spec::reflection::api
