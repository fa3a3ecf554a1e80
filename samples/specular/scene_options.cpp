#include "samples/specular/scene_options.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/base/error.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/camera.h"
#include "engine/scene/gltf_loader.h"
#include "engine/scene/scene_stats.h"

namespace spec::cli {

std::vector<std::string> sceneOptionNames() {
  return {"--scene", "--eye", "--target", "--up", "--fov", "--camera"};
}

std::string sceneOptionsHelp() {
  return "  --scene FILE|builtin   a glTF 2.0 scene (.gltf or .glb), or the built-in sample (default)\n"
         "  --camera NAME          use the scene's camera of that name\n"
         "  --eye X,Y,Z            camera position (overrides the scene camera's)\n"
         "  --target X,Y,Z         point the camera looks at; with --eye or --target the near\n"
         "                         and far planes are fitted to the scene from the new view\n"
         "  --up X,Y,Z             camera up direction (default 0,1,0)\n"
         "  --fov DEG              vertical field of view in degrees, 0.1..179\n";
}

scene::Scene loadSceneFromArguments(const Arguments& args) {
  const std::string source = args.text("--scene").value_or("builtin");
  if (source == "builtin") return scene::makeBuiltinScene();
  // A device or FIFO would be read until it ends, which /dev/zero never does.
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(source, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
      !std::filesystem::is_directory(status))
    fail(source, "not a regular file (a device, FIFO or socket), not a glTF file");
  return scene::loadGltf(source);
}

void namingSceneFile(const Arguments& args, const std::function<void()>& work) {
  const std::string source = args.text("--scene").value_or("builtin");
  try {
    work();
  } catch (const Error& e) {
    const std::string message = e.what();
    if (source == "builtin" || message.rfind(source + ":", 0) == 0) throw;
    fail(source, message);
  }
}

namespace {

// Narrower views are all one pixel; wider ones squeeze everything into the
// middle of the picture (tan of half the angle grows without bound).
constexpr float kMinFovDegrees = 0.1f;
constexpr float kMaxFovDegrees = 179.0f;

std::string sceneLabel(const Arguments& args) {
  const std::string source = args.text("--scene").value_or("builtin");
  return source == "builtin" ? "built-in scene" : source;
}

// A camera that sees the whole scene from the front and above, for scenes
// without one; its near and far planes are fitted once the options are applied.
scene::Camera framingCamera(const scene::SceneStats& stats) {
  scene::Camera camera;
  const glm::vec3 lo = stats.boundsMin, hi = stats.boundsMax;
  if (!(lo.x <= hi.x)) return camera;
  const glm::vec3 center = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
  const float distance = radius / std::sin(glm::radians(camera.yfovDegrees) * 0.5f);
  camera.target = center;
  camera.eye = center + glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f)) * distance;
  return camera;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Blames what set the faulty property: the options when given, else the scene's camera (exit 1).
[[noreturn]] void badCamera(bool fromOptions, const std::string& options, const std::string& sceneCamera,
                            const std::string& problem) {
  if (fromOptions) throw UsageError(options + ": " + problem);
  fail(sceneCamera, problem);
}

void checkCamera(const Arguments& args, const scene::Camera& camera, const std::string& sceneCamera) {
  const bool placed = args.has("--eye") || args.has("--target");
  const glm::vec3 forward = camera.target - camera.eye;
  if (!finite(camera.eye) || !finite(camera.target) || !(glm::length(forward) > 0.0f) ||
      !std::isfinite(glm::length(forward)))
    badCamera(placed, "--eye/--target", sceneCamera,
              "the eye and the target must differ and lie within float range (in single precision they "
              "coincide or their distance overflows)");
  const bool upGiven = args.has("--up");
  if (!finite(camera.up) || !(glm::length(glm::cross(glm::normalize(forward), camera.up)) > 1e-6f))
    badCamera(upGiven || placed, upGiven ? "--up" : "--eye/--target", sceneCamera,
              "the up direction must not be parallel to the view direction");
  if (!(camera.znear > 0.0f && camera.zfar > camera.znear && std::isfinite(camera.zfar * camera.znear)))
    badCamera(placed, "--eye/--target", sceneCamera, "the scene is too far from the eye for float depth");
}

}  // namespace

scene::Camera cameraFromArguments(const Arguments& args, const scene::Scene& scene) {
  const scene::SceneStats stats = scene::computeStats(scene);
  scene::Camera camera;
  std::string sceneCamera = sceneLabel(args) + ": camera";
  bool framing = false;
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
    camera = framingCamera(stats);
    framing = true;
    sceneCamera = sceneLabel(args) + ": the camera framing the scene";
  }
  if (!camera.name.empty()) sceneCamera += " '" + camera.name + "'";
  if (auto eye = args.vec3("--eye")) camera.eye = *eye;
  if (auto target = args.vec3("--target")) camera.target = *target;
  if (auto up = args.vec3("--up")) camera.up = *up;
  if (auto fov = args.number("--fov", kMinFovDegrees, kMaxFovDegrees)) camera.yfovDegrees = *fov;
  checkCamera(args, camera, sceneCamera);
  // The planes follow the camera actually used: a scene camera keeps its own
  // unless the options moved it; every method (Embree too) clips at them.
  if (framing || args.has("--eye") || args.has("--target")) {
    scene::fitDepthRange(camera, stats.boundsMin, stats.boundsMax);
    checkCamera(args, camera, sceneCamera);
  }
  return camera;
}

}  // namespace spec::cli
