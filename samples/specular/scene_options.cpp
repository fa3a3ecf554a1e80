#include "samples/specular/scene_options.h"

#include <cmath>

#include "engine/base/error.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/gltf_loader.h"

namespace spec::cli {

std::vector<std::string> sceneOptionNames() {
  return {"--scene", "--eye", "--target", "--up", "--fov", "--camera"};
}

std::string sceneOptionsHelp() {
  return "  --scene FILE|builtin   a glTF 2.0 scene (.gltf or .glb), or the built-in sample (default)\n"
         "  --camera NAME          use the scene's camera of that name\n"
         "  --eye X,Y,Z            camera position (overrides the scene camera's)\n"
         "  --target X,Y,Z         point the camera looks at\n"
         "  --up X,Y,Z             camera up direction (default 0,1,0)\n"
         "  --fov DEG              vertical field of view in degrees, (0, 180)\n";
}

scene::Scene loadSceneFromArguments(const Arguments& args) {
  const std::string source = args.text("--scene").value_or("builtin");
  if (source == "builtin") return scene::makeBuiltinScene();
  return scene::loadGltf(source);
}

namespace {

// A camera that sees the whole scene from the front and above, for scenes without one.
scene::Camera framingCamera(const scene::Scene& scene) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const scene::Instance& instance : scene.instances) {
    for (const scene::Vertex& v : scene.meshes[instance.mesh].vertices) {
      const glm::vec3 p(instance.transform * glm::vec4(v.position, 1.0f));
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  scene::Camera camera;
  if (!(lo.x <= hi.x)) return camera;
  const glm::vec3 center = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
  const float distance = radius / std::sin(glm::radians(camera.yfovDegrees) * 0.5f);
  camera.target = center;
  camera.eye = center + glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f)) * distance;
  camera.znear = std::max(distance - radius, distance * 1e-3f) * 0.5f;
  camera.zfar = (distance + radius) * 2.0f;
  return camera;
}

}  // namespace

scene::Camera cameraFromArguments(const Arguments& args, const scene::Scene& scene) {
  scene::Camera camera;
  if (auto name = args.text("--camera")) {
    bool found = false;
    for (const scene::Camera& c : scene.cameras) {
      if (c.name == *name) {
        camera = c;
        found = true;
        break;
      }
    }
    if (!found) throw UsageError("--camera " + *name + ": the scene has no camera of that name");
  } else if (!scene.cameras.empty()) {
    camera = scene.cameras.front();
  } else {
    camera = framingCamera(scene);
  }
  if (auto eye = args.vec3("--eye")) camera.eye = *eye;
  if (auto target = args.vec3("--target")) camera.target = *target;
  if (auto up = args.vec3("--up")) camera.up = *up;
  if (auto fov = args.number("--fov", 0.0f, 180.0f)) {
    if (*fov <= 0.0f || *fov >= 180.0f)
      throw UsageError("--fov " + *args.text("--fov") + ": expected degrees strictly between 0 and 180");
    camera.yfovDegrees = *fov;
  }
  const glm::vec3 forward = camera.target - camera.eye;
  if (!(glm::length(forward) > 0.0f))
    throw UsageError("--eye/--target: the eye and the target must differ");
  if (!(glm::length(glm::cross(glm::normalize(forward), camera.up)) > 1e-6f))
    throw UsageError("--up: the up direction must not be parallel to the view direction");
  return camera;
}

}  // namespace spec::cli
