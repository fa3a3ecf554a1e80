#pragma once
// The scaling workload: a mirror sphere (radius 1 at the origin, shape Sphere)
// seen from the eye at (0, 0.5, 6), and objects of about 1k vertices each
// (UV spheres of radius 0.12) placed at random, so a scene's vertex count is
// chosen in steps of about 1k. Where the objects go:
#include <cstdint>

#include "engine/scene/scene.h"

namespace spec::bench {

enum class CloudLayout {
  Around,        // in a shell of radius 1.6..4 around the mirror
  ShadowCone,    // 90% behind the mirror inside the eye's shadow, where it shows nothing
  BehindCamera,  // 90% behind the camera or beside it, outside the view
  // The view turned left so that the mirror stands at its right edge, its
  // right part off screen, and 90% of the objects beyond the view on the
  // mirror's right: their reflections land on the part off screen, outside
  // the mirror's screen rectangle.
  OffScreenReflections,
  // 90% 45 to 90 mirror radii away: reflections of a pixel or less, and
  // beyond the distance where an environment map from the mirror's centre
  // shows them within a pixel at 512x512 (about 42 radii).
  Distant,
};
const char* cloudLayoutName(CloudLayout layout);

// About `vertices` vertices in objects (at least one object), a directional
// light, cameras[0] the benchmark's eye. Deterministic for a layout and count.
scene::Scene makeScalingScene(uint64_t vertices, CloudLayout layout);

}  // namespace spec::bench
