#pragma once
// The meshes and textures of the demo scene that engine/scene's procedural
// set lacks: a concave spherical cap, and small procedural textures (no image files in
// the repository).
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::demo {

// The cap of the sphere of `radius` around the origin within `halfAngle`
// (radians) of its lowest point -Y, wound so its inner side is the front with
// inward normals: a concave mirror, open at the plane y = -radius cos(halfAngle).
scene::Mesh makeSphericalCap(float radius, float halfAngle, uint32_t segments, uint32_t rings);

// A checkerboard of `cells` x `cells` squares in two colours (sRGB bytes).
scene::Texture makeCheckerTexture(const std::string& name, uint32_t size, uint32_t cells,
                                  glm::u8vec3 a, glm::u8vec3 b);
// Wood-like grain: bands along v that waver with u.
scene::Texture makeGrainTexture(const std::string& name, uint32_t size, glm::u8vec3 light,
                                glm::u8vec3 dark);

}  // namespace spec::demo
