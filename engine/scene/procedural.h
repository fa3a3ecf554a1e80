#pragma once
// Procedural meshes for the built-in scene and the tests. Every mesh is an
// indexed triangle list with counter-clockwise front faces, outward unit
// normals and UVs in [0,1]; object space is right-handed with +Y up.
#include <cstdint>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::scene {

// A square of side `size` in the XZ plane at y = 0, centred at the origin,
// facing +Y, split into subdivisions x subdivisions quads (at least 1).
Mesh makePlane(float size, uint32_t subdivisions);

// An axis-aligned box centred at the origin, flat faces, each face split into
// subdivisions x subdivisions quads: 6 (s+1)^2 vertices, 12 s^2 triangles. The
// reflection method moves vertices, not pixels, so a box seen in a mirror needs
// the subdivisions (paper section 4.5).
Mesh makeBox(const glm::vec3& halfExtents, uint32_t subdivisions = 1);

// A UV sphere centred at the origin, poles on the Y axis. `segments` around
// (at least 3), `rings` from pole to pole (at least 2):
// (segments + 1) * (rings + 1) vertices, 2 * segments * (rings - 1) triangles.
Mesh makeUvSphere(float radius, uint32_t segments, uint32_t rings);

// A torus around the Y axis: `segments` around the axis, `sides` around the
// tube (both at least 3): (segments + 1) * (sides + 1) vertices,
// 2 * segments * sides triangles.
Mesh makeTorus(float majorRadius, float minorRadius, uint32_t segments, uint32_t sides);

// The Utah teapot from Newell's 32 bicubic Bézier patches, in Newell's units
// (body radius 2, height 3.15) rotated to +Y up, standing on y = 0, spout
// towards +X. Each patch is tessellated into tessellation x tessellation quads.
//
// Only `body` is a closed, star-shaped surface (around teapotBodyCenter()),
// which is what a reflector needs; to make it so, two features of Newell's data
// are changed (see procedural_teapot.cpp): the knob, whose bulb overhangs its
// neck, is its own mesh and the lid is capped at the neck; the rim's inward
// curl is left out and a flat ring joins the lid to the top of the body.
// Duplicate vertices along patch seams are welded, so `body` is one watertight
// mesh with shared normals. Handle and spout are open tubes that meet the body.
struct Teapot {
  Mesh body;    // body + bottom + lid, closed and star-shaped
  Mesh knob;    // the lid's knob, resting on the lid's cap
  Mesh handle;
  Mesh spout;
};
Teapot makeTeapot(uint32_t tessellation);

// A point on the teapot's axis, inside the body, from which every ray meets
// `body` exactly once (object space, same units as makeTeapot).
glm::vec3 teapotBodyCenter();

}  // namespace spec::scene
