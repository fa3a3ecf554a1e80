// specular render: the rasterizer with exact or environment-mapped reflections,
// the Embree reference, or (--compare) a sheet of all of them side by side.
#include <cstdio>
#include <string>

#include "engine/scene/scene_stats.h"
#include "samples/specular/commands.h"
#include "samples/specular/compare_sheet_render.h"
#include "samples/specular/output_options.h"
#include "samples/specular/output_paths.h"
#include "samples/specular/render_methods.h"
#include "samples/specular/scene_options.h"
#include "samples/specular/solver_arguments.h"

namespace spec::cli {
namespace {

// Memory grows with the pixels: --method none at 8192x8192 peaked at 4.4 GiB
// on lavapipe (measured 2026-12-15), and the sheet of --compare keeps six
// panels and three float renders at once, so it gets a quarter of the pixels.
constexpr uint32_t kMaxSide = 8192;
constexpr uint32_t kMaxCompareSide = 4096;

const char* kRenderHelp =
    "usage: specular render [options]\n"
    "\n"
    "Renders a scene with direct lighting and shadows and writes the picture. Reflections on\n"
    "the scene's reflectors come from the per-vertex exact method (the default), a cube\n"
    "environment map, nothing, or the Embree ray tracer on the CPU (the reference).\n"
    "\n"
    "options:\n"
    "%s"
    "  --size WxH             image size in pixels (default 512x512, at most 8192 a side,\n"
    "                         with --compare at most 4096 a side)\n"
    "  --method exact|envmap|none|embree\n"
    "                         exact: reflected scene vertices (default); envmap: a cube map\n"
    "                         from the reflector's centre; none: no reflections; embree: the\n"
    "                         CPU reference with exact mirror reflections\n"
    "  --compare              write one PNG sheet to --out: exact, envmap (infinite and\n"
    "                         box-projected) and reference side by side, their errors on\n"
    "                         the reflector, and the solver's iteration counts, with the\n"
    "                         metrics under each\n"
    "%s"
    "  --edges refine|clip|vertices\n"
    "                         exact: between the vertices, triangles cut where their\n"
    "                         reflection ends and edges split where it curves (refine,\n"
    "                         default), cut only (clip), or the paper's (vertices)\n"
    "  --reflections all|one  exact: every visible reflection of a vertex on a non-convex\n"
    "                         mesh reflector, one per patch of one curvature, and a second\n"
    "                         one on a concave sphere or ellipsoid (all), or one per\n"
    "                         vertex (one, default)\n"
    "  --envmap-size N        envmap: cube face size, 8..4096 (default 256)\n"
    "  --parallax             envmap: box-projected (parallax-corrected) lookup\n"
    "  --shadow-size N        shadow map texels a side per light layer, 16..8192 (default\n"
    "                         1024); the reference's shadows are exact\n"
    "  --shadow-focus M       directional lights: a second, finer shadow layer over the\n"
    "                         reflectors' bounds grown by M times their size each side,\n"
    "                         0..8 (default 0.5; 0: one layer over the whole scene)\n"
    "  --bounces N            embree: mirror bounces followed per path, 0..16 (default 1)\n"
    "  --threads N            embree: CPU threads, 0 = all cores (default 0)\n"
    "%s"
    "  --validate             enable the Khronos validation layer with synchronization\n"
    "                         validation; any message fails the command\n"
    "  --device N             Vulkan device index (default: $SPECULAR_DEVICE, else the first suitable)\n";

void printSceneSize(const scene::Scene& scene) {
  const scene::SceneStats stats = scene::computeStats(scene);
  std::printf("scene: %llu meshes, %llu instances, %llu vertices, %llu triangles, %llu reflectors, %llu lights\n",
              (unsigned long long)stats.meshes, (unsigned long long)stats.instances,
              (unsigned long long)stats.vertices, (unsigned long long)stats.triangles,
              (unsigned long long)stats.reflectors, (unsigned long long)stats.lights);
}

}  // namespace

int runRender(const std::vector<std::string>& argv) {
  std::vector<std::string> valueOptions = sceneOptionNames();
  for (const std::string& name : outputOptionNames()) valueOptions.push_back(name);
  for (const std::string& name : solverValueOptionNames()) valueOptions.push_back(name);
  for (const char* name :
       {"--size", "--method", "--edges", "--reflections", "--envmap-size", "--shadow-size", "--shadow-focus", "--bounces", "--threads", "--device"})
    valueOptions.push_back(name);
  const Arguments args(argv, valueOptions, {"--compare", "--parallax", "--cpu", "--validate", "--help"});
  if (args.has("--help")) {
    std::printf(kRenderHelp, sceneOptionsHelp().c_str(), solverOptionsHelp().c_str(), outputOptionsHelp().c_str());
    return 0;
  }
  if (!args.positional().empty()) throw UsageError(args.positional()[0] + ": unexpected argument (see --help)");
  // Every option is checked before any work, so a typo costs nothing.
  const OutputOptions output = outputOptionsFromArguments(args);
  const bool compare = args.has("--compare");
  const glm::uvec2 size = args.size("--size", compare ? kMaxCompareSide : kMaxSide).value_or(glm::uvec2(512, 512));
  const std::string method = args.choice("--method", {"exact", "envmap", "none", "embree"}).value_or("exact");
  if (compare && args.text("--method")) throw UsageError("--compare: renders every method; drop --method");
  if (compare && lowerExtension(output.imagePath) != ".png")
    throw UsageError("--out " + output.imagePath + ": --compare writes a .png sheet");
  if (compare && output.maskPath) throw UsageError("--out-mask: --compare writes the sheet only; drop --out-mask");
  // The renderer reaches the module through its public API, which solves on
  // the GPU only; the CPU twin stays with `solve`.
  if (args.has("--cpu")) throw UsageError("--cpu: render solves on the GPU only; `specular solve --cpu` runs the CPU twin");
  reflection::ReflectionRenderOptions options;
  options.width = size.x;
  options.height = size.y;
  options.solver = solverOptionsFromArguments(args);
  const std::string edges = args.choice("--edges", {"refine", "clip", "vertices"}).value_or("refine");
  options.edges = edges == "refine" ? SPECULAR_EDGES_CLIP_AND_REFINE
                  : edges == "clip" ? SPECULAR_EDGES_CLIP
                                    : SPECULAR_EDGES_VERTICES;
  options.severalReflections =
      args.choice("--reflections", {"all", "one"}).value_or("one") == "all";
  options.envMap.faceSize = uint32_t(args.integer("--envmap-size", 8, 4096).value_or(options.envMap.faceSize));
  options.envMap.parallaxCorrected = args.has("--parallax");
  options.renderer.shadows.resolution =
      uint32_t(args.integer("--shadow-size", 16, 8192).value_or(options.renderer.shadows.resolution));
  options.shadowFocusMargin = args.number("--shadow-focus", 0.0f, 8.0f).value_or(options.shadowFocusMargin);
  args.integer("--bounces", 0, 16);
  args.integer("--threads", 0, 1024);
  args.integer("--device", 0, 64);

  const scene::Scene scene = loadSceneFromArguments(args);
  const scene::Camera camera = cameraFromArguments(args, scene);
  printSceneSize(scene);
  std::printf("image: %ux%u, %s\n", size.x, size.y, compare ? "comparison sheet" : ("method " + method).c_str());

  if (compare) {
    GpuSession gpu(args);
    namingSceneFile(args, [&] { renderCompareSheet(args, gpu, scene, camera, options, output); });
    return 0;
  }
  RenderOutput result;
  if (method == "embree") {
    namingSceneFile(args, [&] { result = renderEmbree(args, scene, camera, size.x, size.y); });
  } else {
    GpuSession gpu(args);
    options.method = reflection::parseReflectionMethod(method);
    namingSceneFile(args, [&] { result = renderRaster(gpu, scene, camera, options); });
  }
  writeRenderOutput(output, result.image, reflection::reflectorMask(scene, result.instanceIds, size.x, size.y));
  return 0;
}

}  // namespace spec::cli
