#pragma once
// The meshes and textures of the demo scene that engine/scene's procedural
// set lacks: a concave spherical cap, the kettle's body, and small procedural
// textures (no image files in the repository).
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::demo {

// The cap of the sphere of `radius` around the origin within `halfAngle`
// (radians) of its lowest point -Y, wound so its inner side is the front with
// inward normals: a concave mirror, open at the plane y = -radius cos(halfAngle).
scene::Mesh makeSphericalCap(float radius, float halfAngle, uint32_t segments, uint32_t rings);

// The demo's kettle body in Newell's units, Y up (as engine/scene's teapot): a
// convex surface of revolution, tangent-continuous everywhere and curvature-
// continuous where the dome meets the body, with Newell's upper body (widest,
// radius 2, at height 0.9), a smooth dome for his lid and a rounded foot for
// his flared one, on a flat bottom at height 0. A design decision of the sample
// asset: the reflection method assumes a smooth reflector, and the teapot's
// body (engine/scene) is not one. The flat disc under its knob and the flat
// ring that replaced the rim meet the lid and the body in creases (welded
// normals turn up to 90 degrees within one row of triangles, narrower than a
// texel of the solver's cube map), and its lid's neck and its foot are concave.
// There one vertex has several reflections that appear and vanish in pairs as
// the camera moves, and the one reflection the solver follows jumps between
// them. Star-shaped around teapotBodyCenter(); `segments` around,
// `stepsPerCurve` rows per Bezier segment of the profile (four of them).
scene::Mesh makeKettleBody(uint32_t segments, uint32_t stepsPerCurve);

// A checkerboard of `cells` x `cells` squares in two colours (sRGB bytes).
scene::Texture makeCheckerTexture(const std::string& name, uint32_t size, uint32_t cells,
                                  glm::u8vec3 a, glm::u8vec3 b);
// Wood-like grain: bands along v that waver with u.
scene::Texture makeGrainTexture(const std::string& name, uint32_t size, glm::u8vec3 light,
                                glm::u8vec3 dark);

}  // namespace spec::demo
