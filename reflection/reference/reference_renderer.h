#pragma once
// The Embree CPU reference: renders a scene exactly as the rasterizer does
// (same camera and pixel centres, same materials, lights and BRDF from
// shaders/shared/shading.h), with exact hard shadows and exact mirror
// reflections on reflectors, so every accuracy claim can be checked against it.
//
// Per pixel (centre x + 0.5, y + 0.5): the primary ray's closest hit between
// the camera's near and far planes (view-axis depth, as the rasterizer clips)
// is shaded with emissive + sum over lights of visibility * lightIrradiance *
// brdfCosine; no ambient, background 0. On a reflector the reflected ray is traced while
// fewer than `bounces` reflections have been followed, and
// mirrorReflectance * (its radiance) is added (see shading.h); after the last
// bounce a reflector is shaded with its own BRDF only, as the real-time method
// shows only the first reflection.
#include <cstdint>
#include <vector>

#include "engine/image/image.h"
#include "engine/scene/scene.h"

namespace spec::reference {

struct ReferenceOptions {
  uint32_t width = 0;
  uint32_t height = 0;
  int bounces = 1;              // mirror reflections followed per path (0: none)
  int threads = 0;              // render (and BVH build) threads; 0: all cores
  bool progress = true;         // progress bar on stderr once a render passes one second
  bool instanceIds = false;     // also return the per-pixel instance id
  bool shadowedLights = false;  // also return the per-pixel shadowed-light bits
};

struct ReferenceResult {
  image::ImageRGBA image;  // linear radiance, alpha 1 on hits, 0 on background
  // Instance index + 1 of the primary hit, 0: background, like the
  // rasterizer's id attachment (empty unless options.instanceIds).
  std::vector<uint32_t> instanceIds;
  // Bit l: light l (l < 32) faces the primary hit but is occluded. Where these
  // bits change between neighbours lies an exact shadow boundary, which a
  // filtered shadow map blurs (empty unless options.shadowedLights).
  std::vector<uint32_t> shadowedLights;
  double buildMilliseconds = 0.0;   // Embree scene (BVH) build
  double renderMilliseconds = 0.0;  // tracing and shading all pixels: the frame time
};

// Renders `scene` seen through `camera`. Throws spec::Error naming the input and
// the problem for bad options (zero size, negative bounces or threads), bad
// scene data (out-of-range indices, non-finite vertices, lights or camera) and
// Embree device errors.
ReferenceResult renderReference(const scene::Scene& scene, const scene::Camera& camera,
                                const ReferenceOptions& options);

}  // namespace spec::reference
