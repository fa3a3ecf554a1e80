#include "reflection/reference/reference_renderer.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "engine/scene/camera.h"
#include "engine/scene/light_data.h"
#include "reflection/reference/embree_scene.h"
#include "reflection/reference/parallel_tiles.h"
#include "reflection/reference/radiance_tracer.h"
#include "reflection/reference/reference_input.h"

namespace spec::reference {
namespace {

constexpr uint32_t kTileSize = 16;

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

int threadCount(int requested) {
  if (requested > 0) return requested;
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

ReferenceResult renderReference(const scene::Scene& scene, const scene::Camera& camera,
                                const ReferenceOptions& options) {
  validateReferenceInput(scene, camera, options);
  const int threads = threadCount(options.threads);

  ReferenceResult result;
  const auto buildStart = std::chrono::steady_clock::now();
  const EmbreeScene embree(scene, threads);
  result.buildMilliseconds = millisecondsSince(buildStart);

  std::vector<gpu_shared::LightData> lights;
  lights.reserve(scene.lights.size());
  for (const scene::Light& light : scene.lights) lights.push_back(scene::toLightData(light));
  const RadianceTracer tracer(scene, embree, std::move(lights), options.bounces);

  result.image = image::ImageRGBA(options.width, options.height);
  if (options.instanceIds) result.instanceIds.assign(size_t(options.width) * options.height, 0);
  if (options.shadowedLights) result.shadowedLights.assign(size_t(options.width) * options.height, 0);

  // The rasterizer clips at the near and far planes (depth along the view
  // axis), so primary rays see only [znear, zfar] of that depth too.
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  const auto renderStart = std::chrono::steady_clock::now();
  forEachTile(options.width, options.height, kTileSize, threads, options.progress, [&](const Tile& tile) {
    for (uint32_t y = tile.y0; y < tile.y1; ++y) {
      for (uint32_t x = tile.x0; x < tile.x1; ++x) {
        const scene::Ray ray = scene::primaryRay(camera, options.width, options.height, float(x) + 0.5f,
                                                 float(y) + 0.5f);
        const float axial = glm::dot(ray.direction, forward);
        RadianceTracer::FirstHit first;
        const glm::vec3 radiance =
            tracer.radiance(ray.origin, ray.direction, camera.znear / axial, camera.zfar / axial, &first);
        const size_t pixel = size_t(y) * options.width + x;
        result.image.at(x, y) = glm::vec4(radiance, first.instanceId != 0 ? 1.0f : 0.0f);
        if (options.instanceIds) result.instanceIds[pixel] = first.instanceId;
        if (options.shadowedLights) result.shadowedLights[pixel] = first.shadowedLights;
      }
    }
  });
  result.renderMilliseconds = millisecondsSince(renderStart);
  embree.checkDevice();
  return result;
}

}  // namespace spec::reference
