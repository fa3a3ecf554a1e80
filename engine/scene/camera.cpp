#include "engine/scene/camera.h"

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
