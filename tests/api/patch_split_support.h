#pragma once
// A mesh split into patches the way the module splits a reflector's
// (reflection/api/reflector_patches.h), for the tests that check the split
// and what is built on it.
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"
#include "reflection/api/reflector_patches.h"

namespace spec::api_test {

struct MeshSplit {
  std::vector<float> positions;  // float3 per vertex, as splitIntoPatches reads them
  reflection::api::PatchSplit split;
};

// `mesh` split with its size the largest distance of a vertex from `origin`
// (the reflector's centre in the mesh's space).
MeshSplit splitMesh(const scene::Mesh& mesh, glm::vec3 origin);

}  // namespace spec::api_test
