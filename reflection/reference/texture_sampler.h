#pragma once
// Base colour texture lookup as the rasterizer's sampler does it: an sRGB
// RGBA8 image, bilinear filtering of the decoded (linear) texels, repeat wrap,
// no mipmaps, texel centres at (i + 0.5) / size.
#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::reference {

// Linear RGBA at texture coordinate uv (rgb sRGB-decoded, alpha linear). The
// texture must be non-empty with rgba8.size() == width * height * 4.
glm::vec4 sampleBaseColor(const scene::Texture& texture, glm::vec2 uv);

}  // namespace spec::reference
