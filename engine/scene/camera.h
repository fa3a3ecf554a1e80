#pragma once
// The one camera convention of the project, used by the rasterizer (matrices)
// and the reference renderer (primary rays), so both see the same pixels.
// - View: right-handed look-at, the camera looks down -Z.
// - Projection: Vulkan clip space (depth 0..1, +Y down in framebuffer), so image
//   row 0 is the top of the picture.
// - Pixel (x, y) is sampled at its centre (x + 0.5, y + 0.5).
#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::scene {

glm::mat4 viewMatrix(const Camera& camera);
glm::mat4 projectionMatrix(const Camera& camera, float aspect);

struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;  // unit length
};

// Sets znear and zfar so that the box [lo, hi] lies between the planes, seen
// from the camera's eye along its view axis: far just beyond the box's
// farthest corner, near just before its nearest one, but never closer than
// far / 1000 (an eye inside the box gets that; a D32 float depth buffer
// resolves about 6e-5 of far at the far end then). Leaves the camera as it is
// for an empty box (lo > hi) or one wholly behind the eye.
void fitDepthRange(Camera& camera, const glm::vec3& lo, const glm::vec3& hi);

// The primary ray through the centre of pixel (x, y) of a width x height image.
Ray primaryRay(const Camera& camera, uint32_t width, uint32_t height, float x, float y);

// Projects a world-space point to continuous pixel coordinates (x right, y down,
// pixel centres at +0.5); the inverse of primaryRay. Returns false behind the eye.
bool projectToPixel(const Camera& camera, uint32_t width, uint32_t height, const glm::vec3& point,
                    glm::vec2& pixel);

}  // namespace spec::scene
