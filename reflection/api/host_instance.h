#pragma once
// The HostInstance entry (shared/host_api.h) that tells the host-API shaders
// where one mesh's streams and indices are and how it is placed. Internal to
// reflection/api.
#include <cstdint>

#include <glm/glm.hpp>

#include "reflection/api/api_state.h"
#include "shared/host_api.h"

namespace spec::reflection::api {

gpu_shared::HostInstance drawEntry(const SpecularMesh_T& mesh, const glm::mat4& objectToWorld,
                                   const SpecularMaterial& material, uint32_t resultBase,
                                   uint32_t compactedFirst);

}  // namespace spec::reflection::api
