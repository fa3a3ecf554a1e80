#pragma once
// Meshes as other tools write them, for tests of what the project must accept:
// makeUvSphere's grid with every cell as two triangles, so the first and last
// rows hold zero-area triangles with two corners on the pole (many exporters
// write UV spheres this way, seam vertices duplicated as well).
#include <cstdint>

#include "engine/scene/procedural.h"
#include "engine/scene/scene.h"

namespace spec::testing {

inline scene::Mesh exporterUvSphere(float radius, uint32_t segments, uint32_t rings) {
  scene::Mesh mesh = scene::makeUvSphere(radius, segments, rings);
  mesh.indices.clear();
  for (uint32_t i = 0; i < rings; ++i) {
    for (uint32_t j = 0; j < segments; ++j) {
      const uint32_t a = i * (segments + 1) + j, c = a + 1;
      const uint32_t b = a + segments + 1, d = b + 1;
      mesh.indices.insert(mesh.indices.end(), {a, c, b, c, d, b});
    }
  }
  return mesh;
}

}  // namespace spec::testing
