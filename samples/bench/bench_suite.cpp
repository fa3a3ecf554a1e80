#include "samples/bench/bench_suite.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <sys/utsname.h>
#include <fstream>
#include <thread>

#include "engine/base/error.h"
#include "reflection/reference/reference_renderer.h"
#include "samples/bench/bench_scenes.h"
#include "samples/bench/bench_stats.h"
#include "samples/bench/cloud_solve.h"
#include "samples/bench/image_error.h"
#include "samples/bench/split_frame.h"
#include "samples/host/reflection_frame.h"
#include "shared/host_edges.h"
#include "specular/reflections.h"

namespace spec::bench {
namespace {

using reflection::ReflectionMethod;
using reflection::ReflectionRenderOptions;
using reflection::SolverKind;

double elapsedMs(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

ReflectionRenderOptions methodOptions(const BenchOptions& o, ReflectionMethod method) {
  ReflectionRenderOptions options;
  options.width = o.width;
  options.height = o.height;
  options.method = method;
  options.keepSolverResults = false;  // the copy would be timed
  return options;
}

void addVariantFigures(Results& results, const std::string& section, const std::string& sceneName,
                       const GpuVariant& v, const std::string& parameterName = "", double parameter = 0.0) {
  for (const auto& [key, values] : v.samples) {
    const bool pass = key.rfind("pass ", 0) == 0;
    results.add({pass ? (section == "frame" ? "pass" : section) : section, v.name, sceneName, parameter,
                 parameterName, pass ? key.substr(5) : "frame_wall", median(values), "ms"});
  }
}

struct Reference {
  image::ImageRGBA image;
  image::Mask mask;
};

void addImageError(Results& results, const std::string& section, const std::string& variant,
                   const std::string& sceneName, const scene::Scene& scene,
                   const reflection::ReflectionFrame& frame, const Reference& reference,
                   const std::string& parameterName = "", double parameter = 0.0) {
  const ImageError e = reflectorImageError(frame.image, frame.reflectorMask, reference.image, reference.mask);
  (void)scene;
  results.add({section, variant, sceneName, parameter, parameterName, "image_error_mean", e.mean, "share of 8-bit range"});
  results.add({section, variant, sceneName, parameter, parameterName, "image_error_p99", e.p99, "share of 8-bit range"});
  results.add({section, variant, sceneName, parameter, parameterName, "pixels_over_2of255", e.shareOver2of255, "share"});
}

reference::ReferenceResult renderReference(const scene::Scene& scene, const scene::Camera& camera, uint32_t width,
                                           uint32_t height, int threads) {
  reference::ReferenceOptions options;
  options.width = width;
  options.height = height;
  options.threads = threads;
  options.progress = false;
  options.instanceIds = true;
  return reference::renderReference(scene, camera, options);
}

// ---- frame: every method on the scene ----
Reference frameSection(const gpu::Context& ctx, VkCommandPool pool, const BenchOptions& o, Results& results) {
  const scene::Scene& scene = *o.scene;
  std::vector<GpuVariant> variants;
  auto add = [&](const std::string& name, ReflectionRenderOptions options) {
    variants.push_back(GpuVariant{name, options, {}, {}, {}});
  };
  add("none", methodOptions(o, ReflectionMethod::None));
  for (uint32_t face : {128u, 256u}) {
    ReflectionRenderOptions options = methodOptions(o, ReflectionMethod::EnvMap);
    options.envMap.faceSize = face;
    add("envmap " + std::to_string(face), options);
  }
  ReflectionRenderOptions parallax = methodOptions(o, ReflectionMethod::EnvMap);
  parallax.envMap.parallaxCorrected = true;
  add("envmap 256 parallax", parallax);
  add("exact", methodOptions(o, ReflectionMethod::Exact));
  // A fixed count: a tolerance no step reaches before the last iteration.
  ReflectionRenderOptions fixed = methodOptions(o, ReflectionMethod::Exact);
  fixed.solver.tolerancePx = 1e-3f;
  fixed.solver.maxIterations = 8;
  add("exact fixed 8", fixed);
  ReflectionRenderOptions rh06 = methodOptions(o, ReflectionMethod::Exact);
  rh06.solver.kind = SolverKind::Rh06;
  rh06.solver.maxIterations = 32;
  add("rh06", rh06);

  // The reference: BVH build excluded (a static scene builds once), 1 and all threads.
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  Reference reference;
  {
    reference::ReferenceResult warm = renderReference(scene, o.camera, o.width, o.height, 0);
    reference.image = std::move(warm.image);
    reference.mask = reflection::reflectorMask(scene, warm.instanceIds, o.width, o.height);
  }
  measureVariants(ctx, pool, scene, o.camera, o.repeats, variants);
  std::vector<double> embree1, embreeAll;
  for (int round = 0; round < o.repeats; ++round) {
    embree1.push_back(renderReference(scene, o.camera, o.width, o.height, 1).renderMilliseconds);
    embreeAll.push_back(renderReference(scene, o.camera, o.width, o.height, cores).renderMilliseconds);
  }
  for (const GpuVariant& v : variants) {
    addVariantFigures(results, "frame", o.sceneName, v);
    if (v.name != "none") addImageError(results, "frame", v.name, o.sceneName, scene, v.first, reference);
  }
  results.add({"frame", "embree 1 thread", o.sceneName, 0, "", "frame_wall", median(embree1), "ms"});
  results.add({"frame", "embree " + std::to_string(cores) + " threads", o.sceneName, 0, "", "frame_wall",
               median(embreeAll), "ms"});
  // Ratios of medians taken in the same rounds.
  const double none = medianOf(variants[0], "wall");
  for (const GpuVariant& v : variants)
    if (v.name != "none" && none > 0.0)
      results.add({"frame", v.name, o.sceneName, 0, "", "frame_wall_over_none", medianOf(v, "wall") / none, "ratio"});
  const double exact = medianOf(variants[4], "wall");
  results.add({"frame", "exact", o.sceneName, 0, "", "frame_wall_over_envmap_128", exact / medianOf(variants[1], "wall"), "ratio"});
  results.add({"frame", "exact", o.sceneName, 0, "", "frame_wall_over_embree_all_threads", exact / median(embreeAll), "ratio"});
  results.add({"frame", "exact", o.sceneName, 0, "", "frame_wall_over_embree_1_thread", exact / median(embree1), "ratio"});
  return reference;
}

// ---- sweep: tolerance and maximum iterations, both solvers ----
struct SweepPoint {
  SolverKind kind;
  std::string parameterName;
  double parameter;
  reflection::SolverOptions options;
};

std::vector<SweepPoint> sweepPoints(bool quick) {
  std::vector<SweepPoint> points;
  for (SolverKind kind : {SolverKind::Robust, SolverKind::Rh06}) {
    reflection::SolverOptions base;
    base.kind = kind;
    base.maxIterations = kind == SolverKind::Robust ? 24 : 32;
    const std::vector<float> tolerances = quick ? std::vector<float>{1.0f, 0.25f}
                                                : std::vector<float>{2.0f, 1.0f, 0.5f, 0.25f, 0.1f, 0.05f};
    for (float t : tolerances) {
      SweepPoint p{kind, "tolerance_px", t, base};
      p.options.tolerancePx = t;
      points.push_back(p);
    }
    const std::vector<uint32_t> iterations = quick ? std::vector<uint32_t>{2, 8}
                                                   : std::vector<uint32_t>{1, 2, 3, 4, 6, 8, 12, 16, 24, 32};
    for (uint32_t n : iterations) {
      SweepPoint p{kind, "max_iterations", double(n), base};
      p.options.maxIterations = n;
      points.push_back(p);
    }
  }
  return points;
}

void sweepSection(const gpu::Context& ctx, VkCommandPool pool, const BenchOptions& o, const Reference& reference,
                  Results& results) {
  const size_t cloudSize = o.quick ? 10000 : 100000;
  reflection::SolverPass pass = reflection::createSolverPass(ctx);
  {
    CloudSolver cloud(ctx, pool, pass, cloudSize);
    const std::string cloudName = "cloud " + std::to_string(cloudSize);
    const std::vector<SweepPoint> points = sweepPoints(o.quick);
    std::vector<CloudSolveStats> accuracy;
    for (const SweepPoint& p : points) accuracy.push_back(cloud.solve(CloudReflector::Analytic, p.options, true));
    std::vector<std::vector<double>> times(points.size());
    for (int round = 0; round < o.repeats; ++round)
      for (size_t i = 0; i < points.size(); ++i)
        times[i].push_back(cloud.solve(CloudReflector::Analytic, points[i].options, false).milliseconds);
    for (size_t i = 0; i < points.size(); ++i) {
      const SweepPoint& p = points[i];
      const std::string variant = reflection::solverKindName(p.kind);
      const double ms = median(times[i]);
      results.add({"sweep", variant, cloudName, p.parameter, p.parameterName, "solver", ms, "ms"});
      results.add({"sweep", variant, cloudName, p.parameter, p.parameterName, "solver_per_vertex",
                   ms * 1e6 / double(cloudSize), "ns/vertex"});
      results.add({"sweep", variant, cloudName, p.parameter, p.parameterName, "mean_iterations",
                   accuracy[i].meanIterations, "iterations"});
      results.add({"sweep", variant, cloudName, p.parameter, p.parameterName, "p95_iterations",
                   accuracy[i].p95Iterations, "iterations"});
      results.add({"sweep", variant, cloudName, p.parameter, p.parameterName, "vertices_over_1px",
                   accuracy[i].shareOverOnePx, "share"});
    }
    // The solver on the mesh cube maps at the default settings (the goal's 150 ns).
    for (CloudReflector r : {CloudReflector::CubeMap128, CloudReflector::CubeMap512}) {
      reflection::SolverOptions options;
      const CloudSolveStats a = cloud.solve(r, options, true);
      std::vector<double> ms;
      for (int round = 0; round < o.repeats; ++round) ms.push_back(cloud.solve(r, options, false).milliseconds);
      const std::string variant = std::string("robust ") + cloudReflectorName(r);
      results.add({"solver", variant, cloudName, 0, "", "solver_per_vertex", median(ms) * 1e6 / double(cloudSize), "ns/vertex"});
      results.add({"solver", variant, cloudName, 0, "", "vertices_over_1px", a.shareOverOnePx, "share"});
      results.add({"solver", variant, cloudName, 0, "", "mean_iterations", a.meanIterations, "iterations"});
    }
    // The scene's image error at each point (one frame each: the error, not the time).
    for (const SweepPoint& p : points) {
      ReflectionRenderOptions options = methodOptions(o, ReflectionMethod::Exact);
      options.solver = p.options;
      const reflection::ReflectionFrame frame =
          reflection::renderWithReflections(ctx, pool, *o.scene, o.camera, options);
      addImageError(results, "sweep", reflection::solverKindName(p.kind), o.sceneName, *o.scene, frame, reference,
                    p.parameterName, p.parameter);
    }
  }
  reflection::destroySolverPass(ctx.device, pass);
}

// ---- scaling: 1k..1M vertices ----
void scalingSection(const gpu::Context& ctx, VkCommandPool pool, const BenchOptions& o, Results& results) {
  const std::vector<uint64_t> counts = o.quick ? std::vector<uint64_t>{1000, 10000}
                                               : std::vector<uint64_t>{1000, 10000, 100000, 1000000};
  struct Case {
    CloudLayout layout;
    uint64_t vertices;
  };
  std::vector<Case> cases;
  for (uint64_t n : counts) cases.push_back({CloudLayout::Around, n});
  for (uint64_t n : o.quick ? std::vector<uint64_t>{10000} : std::vector<uint64_t>{100000, 1000000})
    for (CloudLayout layout : {CloudLayout::ShadowCone, CloudLayout::BehindCamera,
                               CloudLayout::OffScreenReflections, CloudLayout::Distant})
      cases.push_back({layout, n});
  const int repeats = o.quick ? std::min(o.repeats, 3) : o.repeats;
  for (const Case& c : cases) {
    const scene::Scene scene = makeScalingScene(c.vertices, c.layout);
    // The edge pass keeps a vertex slot for every index of the frame in one
    // buffer: at 1M vertices about 199 MB, beyond lavapipe's 128 MiB
    // maxStorageBufferRange (most desktop GPUs allow 4 GiB). Where the device
    // would refuse it, the paper's edges, named in the scene.
    uint64_t indices = 0;
    for (const scene::Instance& instance : scene.instances) indices += scene.meshes[instance.mesh].indices.size();
    const bool paperEdges =
        indices * sizeof(gpu_shared::HostEdgeVertex) > ctx.properties.limits.maxStorageBufferRange;
    const std::string sceneName = std::string(cloudLayoutName(c.layout)) + " " + std::to_string(c.vertices) +
                                  (paperEdges ? ", paper's edges" : "");
    if (o.progress) o.progress("scaling: " + sceneName);
    std::vector<GpuVariant> variants;
    for (ReflectionMethod m : {ReflectionMethod::None, ReflectionMethod::Exact}) {
      ReflectionRenderOptions options = methodOptions(o, m);
      if (paperEdges) options.edges = SPECULAR_EDGES_VERTICES;
      variants.push_back(GpuVariant{reflection::reflectionMethodName(m), options, {}, {}, {}});
    }
    measureVariants(ctx, pool, scene, scene.cameras[0], repeats, variants);
    for (const GpuVariant& v : variants)
      addVariantFigures(results, "scaling", sceneName, v, "vertices", double(c.vertices));
    results.add({"scaling", "exact", sceneName, double(c.vertices), "vertices", "frame_wall_over_none",
                 medianOf(variants[1], "wall") / medianOf(variants[0], "wall"), "ratio"});
  }
  // The solver alone on clouds of the same sizes.
  reflection::SolverPass pass = reflection::createSolverPass(ctx);
  for (uint64_t n : counts) {
    CloudSolver cloud(ctx, pool, pass, n);
    std::vector<double> ms;
    cloud.solve(CloudReflector::Analytic, {}, false);
    for (int round = 0; round < repeats; ++round) ms.push_back(cloud.solve(CloudReflector::Analytic, {}, false).milliseconds);
    results.add({"scaling", "solver robust analytic", "cloud " + std::to_string(n), double(n), "vertices", "solver",
                 median(ms), "ms"});
  }
  reflection::destroySolverPass(ctx.device, pass);
}

// ---- startup: creating the method and its first frame ----
void startupSection(const gpu::Context& ctx, VkCommandPool pool, const BenchOptions& o, Results& results) {
  std::map<std::string, std::vector<double>> samples;
  for (int round = 0; round < o.repeats; ++round) {
    for (ReflectionMethod m : {ReflectionMethod::None, ReflectionMethod::Exact}) {
      const auto start = std::chrono::steady_clock::now();
      reflection::renderWithReflections(ctx, pool, *o.scene, o.camera, methodOptions(o, m));
      samples[reflection::reflectionMethodName(m)].push_back(elapsedMs(start));
    }
  }
  for (const auto& [name, values] : samples)
    results.add({"startup", name, o.sceneName, 0, "", "create_and_first_frame", median(values), "ms"});
  results.add({"startup", "exact", o.sceneName, 0, "", "over_none", median(samples["exact"]) - median(samples["none"]), "ms"});
}

// ---- rules: every skipping rule on and off ----
struct RuleCase {
  std::string name;
  const scene::Scene* scene;  // where the rule has work to skip
  std::string sceneName;
  std::function<void(ReflectionRenderOptions&)> turnOff;
  std::string pass;  // the pass the rule spares work ("pass module solve", ...)
  // Applied to both variants first (another rule off that would leave this one nothing to do).
  std::function<void(ReflectionRenderOptions&)> setUp = {};
  bool iterationFigures = false;  // the solver's iterations on and off, and the frame over none's
};

// A result a skipping rule left unsolved: every 32-bit word is SPEC_SOLVER_NO_REFLECTION.
bool skippedByRule(const gpu_shared::SolverResult& r) {
  uint32_t words[sizeof(r) / 4];
  std::memcpy(words, &r, sizeof(r));
  return std::all_of(std::begin(words), std::end(words), [](uint32_t w) { return w == SPEC_SOLVER_NO_REFLECTION; });
}

uint32_t subgroupSize(const gpu::Context& ctx) {
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  properties.pNext = &subgroup;
  vkGetPhysicalDeviceProperties2(ctx.physicalDevice, &properties);
  return std::max(subgroup.subgroupSize, 1u);
}

// Iterations (mean, p95) of the vertices that end no_reflection, and the mean
// of those that converge, read from one untimed frame with the results kept;
// and the lanes' efficiency: the iterations done over those a subgroup runs
// (each group of `lanes` consecutive vertices as long as its slowest), the
// most that ordering or grouping the lanes could gain on the iteration loop.
void addIterationFigures(const gpu::Context& ctx, VkCommandPool pool, const scene::Scene& scene,
                         const scene::Camera& camera, const std::string& sceneName, const GpuVariant& v,
                         Results& results) {
  ReflectionRenderOptions options = v.options;
  options.keepSolverResults = true;
  const reflection::ReflectionFrame frame = reflection::renderWithReflections(ctx, pool, scene, camera, options);
  const uint32_t lanes = subgroupSize(ctx);
  std::vector<double> none, converged;
  double done = 0.0, run = 0.0;
  for (const reflection::ReflectorSolve& solve : frame.solves) {
    for (size_t first = 0; first < solve.results.size(); first += lanes) {
      const size_t end = std::min(solve.results.size(), first + lanes);
      uint32_t slowest = 0;
      for (size_t i = first; i < end; ++i) {
        const gpu_shared::SolverResult& r = solve.results[i];
        if (skippedByRule(r)) continue;
        if (r.status == SPEC_SOLVER_NO_REFLECTION) none.push_back(r.iterations);
        if (r.status == SPEC_SOLVER_CONVERGED) converged.push_back(r.iterations);
        done += r.iterations;
        slowest = std::max(slowest, r.iterations);
      }
      run += double(slowest) * double(lanes);
    }
  }
  results.add({"rules", v.name, sceneName, double(lanes), "subgroup_size", "lane_efficiency",
               run > 0.0 ? done / run : 1.0, "share of lane iterations"});
  results.add({"rules", v.name, sceneName, 0, "", "no_reflection_mean_iterations", mean(none), "iterations"});
  results.add({"rules", v.name, sceneName, 0, "", "no_reflection_p95_iterations", percentile(none, 0.95),
               "iterations"});
  results.add({"rules", v.name, sceneName, 0, "", "converged_mean_iterations", mean(converged), "iterations"});
}

void rulesSection(const gpu::Context& ctx, VkCommandPool pool, const BenchOptions& o, Results& results) {
  const uint64_t vertices = o.quick ? 10000 : 100000;
  const scene::Scene shadow = makeScalingScene(vertices, CloudLayout::ShadowCone);
  const scene::Scene behind = makeScalingScene(vertices, CloudLayout::BehindCamera);
  const scene::Scene offScreen = makeScalingScene(vertices, CloudLayout::OffScreenReflections);
  const scene::Scene distant = makeScalingScene(vertices, CloudLayout::Distant);
  const std::string suffix = " " + std::to_string(vertices);
  // The vertex rule on shadow-cone scenes with the instance rule off (it
  // would take the hidden objects out whole), at 100k and 1M vertices.
  const uint64_t largeVertices = o.quick ? 0 : 1000000;
  const scene::Scene largeShadow = o.quick ? scene::Scene{} : makeScalingScene(largeVertices, CloudLayout::ShadowCone);
  auto instancesSolved = [](ReflectionRenderOptions& r) { r.disabledSkipRules |= SPECULAR_SKIP_HIDDEN_INSTANCES; };
  auto noReflectionLate = [](ReflectionRenderOptions& r) {
    r.disabledSkipRules |= SPECULAR_SKIP_NO_REFLECTION_EARLY;
  };
  std::vector<RuleCase> rules = {
      {"reflector own vertices", o.scene, o.sceneName,
       [](ReflectionRenderOptions& r) { r.disabledSkipRules |= SPECULAR_SKIP_REFLECTOR_OWN_VERTICES; },
       "pass module solve"},
      {"hidden instances", &shadow, "shadow cone" + suffix,
       [](ReflectionRenderOptions& r) { r.disabledSkipRules |= SPECULAR_SKIP_HIDDEN_INSTANCES; },
       "pass module solve"},
      {"forward frustum culling", &behind, "behind camera" + suffix,
       [](ReflectionRenderOptions& r) { r.renderer.cullOutsideView = false; }, "pass forward"},
      {"no reflection early", &shadow, "shadow cone" + suffix + ", instances solved", noReflectionLate,
       "pass module solve", instancesSolved, true},
      {"outside reflector rect", &offScreen, "off-screen reflections" + suffix,
       [](ReflectionRenderOptions& r) { r.disabledSkipRules |= SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT; },
       "pass module reflected scene"},
      {"outside reflector rect", &distant, "distant" + suffix,
       [](ReflectionRenderOptions& r) { r.disabledSkipRules |= SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT; },
       "pass module reflected scene"},
      {"distant by environment map", &distant, "distant" + suffix,
       [](ReflectionRenderOptions& r) { r.disabledSkipRules |= SPECULAR_SKIP_DISTANT_BY_ENVMAP; },
       "pass module solve"},
  };
  // At 1M solved vertices the edge pass's buffers exceed lavapipe's 128 MiB
  // storage-buffer range: the paper's edges there.
  auto instancesSolvedPaperEdges = [](ReflectionRenderOptions& r) {
    r.disabledSkipRules |= SPECULAR_SKIP_HIDDEN_INSTANCES;
    r.edges = SPECULAR_EDGES_VERTICES;
  };
  if (largeVertices > 0)
    rules.push_back({"no reflection early", &largeShadow,
                     "shadow cone " + std::to_string(largeVertices) + ", instances solved, paper's edges",
                     noReflectionLate, "pass module solve", instancesSolvedPaperEdges, true});
  for (const RuleCase& rule : rules) {
    if (o.progress) o.progress("rule: " + rule.name + " (" + rule.sceneName + ")");
    std::vector<GpuVariant> variants(rule.iterationFigures ? 3 : 2);
    variants[0].name = rule.name + " on";
    variants[0].options = methodOptions(o, ReflectionMethod::Exact);
    if (rule.setUp) rule.setUp(variants[0].options);
    variants[1].name = rule.name + " off";
    variants[1].options = variants[0].options;
    rule.turnOff(variants[1].options);
    if (rule.iterationFigures) {
      variants[2].name = rule.name + " none";
      variants[2].options = methodOptions(o, ReflectionMethod::None);
    }
    const scene::Camera& camera = rule.scene->cameras.empty() ? o.camera : rule.scene->cameras[0];
    measureVariants(ctx, pool, *rule.scene, camera, o.repeats, variants);
    const double on = medianOf(variants[0], "wall"), off = medianOf(variants[1], "wall");
    for (const GpuVariant& v : variants) addVariantFigures(results, "rules", rule.sceneName, v);
    if (rule.iterationFigures) {
      const double none = medianOf(variants[2], "wall");
      for (int i = 0; i < 2; ++i) {
        addIterationFigures(ctx, pool, *rule.scene, camera, rule.sceneName, variants[i], results);
        results.add({"rules", variants[i].name, rule.sceneName, 0, "", "frame_wall_over_none",
                     none > 0.0 ? medianOf(variants[i], "wall") / none : 0.0, "ratio"});
      }
    }
    results.add({"rules", rule.name, rule.sceneName, 0, "", "saving", off > 0.0 ? 1.0 - on / off : 0.0,
                 "share of the frame"});
    const double passOn = medianOf(variants[0], rule.pass), passOff = medianOf(variants[1], rule.pass);
    results.add({"rules", rule.name, rule.sceneName, 0, "", "saving " + rule.pass.substr(5),
                 passOff > 0.0 ? 1.0 - passOn / passOff : 0.0, "share of the pass"});
  }
  // Lazy solver pipelines save start-up, not frame time.
  if (o.progress) o.progress("rule: unused solver pipelines");
  std::vector<double> on, off;
  for (int round = 0; round < o.repeats; ++round) {
    for (bool lazy : {true, false}) {
      ReflectionRenderOptions options = methodOptions(o, ReflectionMethod::Exact);
      if (!lazy) options.disabledSkipRules |= SPECULAR_SKIP_UNUSED_SOLVER_PIPELINES;
      const auto start = std::chrono::steady_clock::now();
      reflection::renderWithReflections(ctx, pool, *o.scene, o.camera, options);
      (lazy ? on : off).push_back(elapsedMs(start));
    }
  }
  results.add({"rules", "unused solver pipelines on", o.sceneName, 0, "", "create_and_first_frame", median(on), "ms"});
  results.add({"rules", "unused solver pipelines off", o.sceneName, 0, "", "create_and_first_frame", median(off), "ms"});
  results.add({"rules", "unused solver pipelines", o.sceneName, 0, "", "saving", 1.0 - median(on) / median(off),
               "share of start-up"});
}

}  // namespace

void runBenchmark(const gpu::Context& ctx, VkCommandPool pool, const BenchOptions& o, Results& results) {
  if (!o.scene) fail("bench", "no scene");
  results.quick = o.quick;
  results.repeats = o.repeats;
  auto progress = [&](const std::string& line) {
    if (o.progress) o.progress(line);
  };
  if (o.rulesOnly) {
    rulesSection(ctx, pool, o, results);
    return;
  }
  progress("frame: every method on " + o.sceneName);
  const Reference reference = frameSection(ctx, pool, o, results);
  progress("startup");
  startupSection(ctx, pool, o, results);
  progress("sweep: tolerance and iterations");
  sweepSection(ctx, pool, o, reference, results);
  scalingSection(ctx, pool, o, results);
  rulesSection(ctx, pool, o, results);
}

Machine describeMachine(const gpu::Context& ctx) {
  Machine m;
  utsname names{};
  if (uname(&names) == 0) m.host = std::string(names.sysname) + " " + names.release + " " + names.machine;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) m.cpu = line.substr(colon + 2);
      break;
    }
  }
  m.cores = std::thread::hardware_concurrency();
  m.device = ctx.properties.deviceName;
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  properties.pNext = &driver;
  vkGetPhysicalDeviceProperties2(ctx.physicalDevice, &properties);
  m.driver = std::string(driver.driverName) + " " + driver.driverInfo;
  const uint32_t v = ctx.properties.apiVersion;
  m.vulkan = std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
             std::to_string(VK_API_VERSION_PATCH(v));
  return m;
}

}  // namespace spec::bench
