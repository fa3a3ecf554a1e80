#pragma once
// The numbering of a scene's world-space vertices that the solver's results
// follow, one SolverResult per entry: instance after instance in scene order,
// each instance's mesh vertices in mesh order (a mesh placed twice has two
// ranges). CPU only.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::reflection {

struct WorldVertexLayout {
  std::vector<uint32_t> instanceBase;  // first world vertex of each instance
  uint32_t count = 0;                  // world vertices in all
};

// Throws spec::Error for an out-of-range mesh or more than 2^32 - 1 vertices.
WorldVertexLayout worldVertexLayout(const scene::Scene& scene);

// Every world vertex (xyz, w = 1) in layout order.
std::vector<glm::vec4> worldPositions(const scene::Scene& scene, const WorldVertexLayout& layout);

}  // namespace spec::reflection
