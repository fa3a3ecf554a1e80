#pragma once
// glTF 2.0 (.gltf with embedded or external buffers, and .glb) into a Scene.
//
// What is read: the default scene (or scene 0, or every root node when the
// file has no scenes), node TRS/matrix transforms composed to world transforms;
// triangle primitives (TRIANGLES, and STRIP/FAN converted to lists) with
// POSITION, NORMAL (area-weighted when absent), TEXCOORD_0 and indices
// (generated when absent), each primitive becoming one Mesh and one Instance;
// metallic-roughness materials with the base colour texture decoded to RGBA8
// (glTF's default material for primitives without one); perspective cameras,
// in node order (orthographic ones are left out: the renderers cannot draw
// them); KHR_lights_punctual lights. Primitives and materials that several
// nodes use are converted once and shared. Skins, morph targets, animations and
// other material extensions are ignored; a file that *requires* an extension
// other than KHR_lights_punctual is rejected.
//
// Reflectors: an instance is a reflector when its material is a perfect mirror
// (metallicFactor 1 and roughnessFactor 0), or when its node's extras hold
// "reflector": { "shape": "sphere" | "ellipsoid" | "mesh" (default mesh),
//                "center": [x, y, z] (world space, optional) }.
//
// Every problem with the file throws spec::Error with one line
// "<path>: <problem>" (quoted content cut to 200 characters); nothing is read
// before it is range-checked. Hostile files meet stated limits, checked before
// anything is allocated (engine/scene/gltf/limits.h):
// - the scene and each file it names: a regular file (not a FIFO, device or
//   directory) of at most 1 GiB;
// - JSON: at most 256 levels deep and 2^24 values; every index, offset,
//   stride and count an exact non-negative integer in range;
// - accessor reads: at most 64 MiB plus 16 bytes per byte of file (and 1 GiB)
//   per scene; an accessor without a buffer view (zeros) no more bytes than
//   the file has;
// - images: at most 2^26 pixels, measured from the header before decoding.
// Node hierarchies of any depth load (the walk does not recurse).
#include <string>

#include "engine/scene/scene.h"

namespace spec::scene {

Scene loadGltf(const std::string& path);

}  // namespace spec::scene
