#include "samples/host/iteration_image.h"

#include <algorithm>
#include <string>

#include "engine/base/error.h"
#include "engine/scene/camera.h"

namespace spec::reflection {

glm::vec3 iterationColor(uint32_t iterations, uint32_t maxIterations) {
  const float t = std::clamp(float(iterations) / float(std::max(maxIterations, 1u)), 0.0f, 1.0f);
  // blue -> green -> yellow -> red, linear radiance in [0, 1].
  const glm::vec3 stops[] = {{0.05f, 0.1f, 1.0f}, {0.0f, 0.9f, 0.2f}, {1.0f, 0.9f, 0.0f},
                             {1.0f, 0.05f, 0.0f}};
  const float x = t * 3.0f;
  const int i = std::min(int(x), 2);
  return glm::mix(stops[i], stops[i + 1], x - float(i));
}

image::ImageRGBA iterationImage(const scene::Camera& camera, uint32_t width, uint32_t height,
                                std::span<const gpu_shared::SolverResult> results,
                                uint32_t maxIterations, const image::ImageRGBA& background,
                                const image::Mask* onlyWhere, uint32_t radius) {
  if (width == 0 || height == 0) fail("iteration image", "zero size");
  if (maxIterations == 0) fail("iteration image", "maxIterations is 0");
  const bool hasBackground = !background.pixels.empty();
  if (hasBackground && (background.width != width || background.height != height))
    fail("iteration image background", "size differs from " + std::to_string(width) + "x" +
                                           std::to_string(height));
  if (onlyWhere && (onlyWhere->width != width || onlyWhere->height != height))
    fail("iteration image mask", "size differs from the image");
  image::ImageRGBA out = hasBackground ? background : image::ImageRGBA(width, height, {0, 0, 0, 1});
  const int r = int(radius);
  for (const gpu_shared::SolverResult& result : results) {
    if (result.status != SPEC_SOLVER_CONVERGED) continue;
    glm::vec2 pixel;
    if (!scene::projectToPixel(camera, width, height, glm::vec3(result.pointLength), pixel))
      continue;
    const int cx = int(std::floor(pixel.x)), cy = int(std::floor(pixel.y));
    const glm::vec4 color(iterationColor(result.iterations, maxIterations), 1.0f);
    for (int y = cy - r; y <= cy + r; ++y) {
      for (int x = cx - r; x <= cx + r; ++x) {
        if (x < 0 || y < 0 || x >= int(width) || y >= int(height)) continue;
        if (onlyWhere && onlyWhere->at(uint32_t(x), uint32_t(y)) == 0) continue;
        out.at(uint32_t(x), uint32_t(y)) = color;
      }
    }
  }
  return out;
}

}  // namespace spec::reflection
