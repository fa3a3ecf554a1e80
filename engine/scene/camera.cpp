#include "engine/scene/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace spec::scene {

glm::mat4 viewMatrix(const Camera& camera) {
  return glm::lookAtRH(camera.eye, camera.target, camera.up);
}

glm::mat4 projectionMatrix(const Camera& camera, float aspect) {
  glm::mat4 projection =
      glm::perspectiveRH_ZO(glm::radians(camera.yfovDegrees), aspect, camera.znear, camera.zfar);
  projection[1][1] = -projection[1][1];  // Vulkan's framebuffer Y points down
  return projection;
}

void fitDepthRange(Camera& camera, const glm::vec3& lo, const glm::vec3& hi) {
  if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z)) return;
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  float nearest = INFINITY, farthest = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
    const float depth = glm::dot(p - camera.eye, forward);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
  if (!(farthest > 0.0f)) return;
  camera.zfar = farthest * 1.01f;
  camera.znear = std::max(nearest * 0.99f, camera.zfar * 1e-3f);
}

Ray primaryRay(const Camera& camera, uint32_t width, uint32_t height, float x, float y) {
  const float tanHalf = std::tan(glm::radians(camera.yfovDegrees) * 0.5f);
  const float aspect = float(width) / float(height);
  const float ndcX = 2.0f * x / float(width) - 1.0f;
  const float ndcY = 2.0f * y / float(height) - 1.0f;
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::vec3 up = glm::cross(right, forward);
  const glm::vec3 direction = forward + right * (ndcX * tanHalf * aspect) - up * (ndcY * tanHalf);
  return {camera.eye, glm::normalize(direction)};
}

bool projectToPixel(const Camera& camera, uint32_t width, uint32_t height, const glm::vec3& point,
                    glm::vec2& pixel) {
  const glm::vec4 clip = projectionMatrix(camera, float(width) / float(height)) *
                         viewMatrix(camera) * glm::vec4(point, 1.0f);
  if (clip.w <= 0.0f) return false;
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  pixel = (ndc * 0.5f + 0.5f) * glm::vec2(float(width), float(height));
  return true;
}

}  // namespace spec::scene
