#include "samples/specular/compare_sheet_render.h"

#include <cstdio>

#include "engine/image/compare.h"
#include "engine/image/png_io.h"
#include "engine/image/tonemap.h"
#include "samples/host/iteration_image.h"
#include "samples/specular/compare_sheet.h"
#include "samples/specular/render_methods.h"

namespace spec::cli {
namespace {

// Pixels where both the raster and the reference see a reflector: the only
// pixels where the two methods' reflections can be compared like with like.
image::Mask commonMask(const image::Mask& a, const image::Mask& b) {
  image::Mask mask = a;
  for (size_t i = 0; i < mask.values.size(); ++i) mask.values[i] = a.values[i] && b.values[i] ? 1 : 0;
  return mask;
}

std::string metricsCaption(const image::CompareResult& r) {
  char text[256];
  std::snprintf(text, sizeof(text), "on the reflector (%llu px):\nMAE %.4f  RMSE %.4f\nPSNR %.1f dB  over 2/255 %.1f%%",
                (unsigned long long)r.pixelCount, r.meanAbsError, r.rmse, r.psnr, 100.0 * r.shareOverThreshold);
  return text;
}

image::ImageRGBA dimmed(const image::ImageRGBA& picture, float factor) {
  image::ImageRGBA result = picture;
  for (glm::vec4& p : result.pixels) p = glm::vec4(glm::vec3(p) * factor, p.a);
  return result;
}

}  // namespace

void renderCompareSheet(const Arguments& args, GpuSession& gpu, const scene::Scene& scene,
                        const scene::Camera& camera, const reflection::ReflectionRenderOptions& options,
                        const OutputOptions& output) {
  const uint32_t w = options.width, h = options.height;
  std::printf("-- exact\n");
  reflection::ReflectionRenderOptions exactOptions = options;
  exactOptions.method = reflection::ReflectionMethod::Exact;
  const RenderOutput exact = renderRaster(gpu, scene, camera, exactOptions);
  std::printf("-- envmap\n");
  reflection::ReflectionRenderOptions envOptions = options;
  envOptions.method = reflection::ReflectionMethod::EnvMap;
  envOptions.envMap.parallaxCorrected = false;
  const RenderOutput envmap = renderRaster(gpu, scene, camera, envOptions);
  // The variant games ship, so the exact method is measured against a fair baseline too.
  std::printf("-- envmap, box-projected\n");
  envOptions.envMap.parallaxCorrected = true;
  const RenderOutput parallax = renderRaster(gpu, scene, camera, envOptions);
  std::printf("-- embree reference\n");
  const RenderOutput reference = renderEmbree(args, scene, camera, w, h);

  const image::Mask mask = commonMask(reflection::reflectorMask(scene, exact.instanceIds, w, h),
                                      reflection::reflectorMask(scene, reference.instanceIds, w, h));
  image::CompareOptions compare;
  compare.toneMap = output.toneMap;
  compare.mask = &mask;
  const image::CompareResult exactError = image::compareImages(exact.image, reference.image, compare);
  const image::CompareResult envError = image::compareImages(envmap.image, reference.image, compare);
  const image::CompareResult parallaxError =
      image::compareImages(parallax.image, reference.image, compare);
  std::printf("exact  vs reference: %s\n", image::formatCompareText(exactError).c_str());
  std::printf("envmap vs reference: %s\n", image::formatCompareText(envError).c_str());
  std::printf("box-projected envmap vs reference: %s\n",
              image::formatCompareText(parallaxError).c_str());
  if (exactError.meanAbsError > 0.0)
    std::printf("envmap / exact mean error: %.1fx, box-projected envmap / exact: %.1fx\n",
                envError.meanAbsError / exactError.meanAbsError,
                parallaxError.meanAbsError / exactError.meanAbsError);

  std::vector<gpu_shared::SolverResult> results;
  for (const reflection::ReflectorSolve& solve : exact.solves)
    results.insert(results.end(), solve.results.begin(), solve.results.end());
  const image::ImageRGBA iterations = reflection::iterationImage(
      camera, w, h, results, exactOptions.solver.maxIterations, dimmed(exact.image, 0.25f), &mask);

  std::vector<SheetPanel> panels = {
      {"exact (this method)", image::toneMap(exact.image, output.toneMap), metricsCaption(exactError)},
      {"environment map", image::toneMap(envmap.image, output.toneMap), metricsCaption(envError)},
      {"envmap, box-projected", image::toneMap(parallax.image, output.toneMap),
       metricsCaption(parallaxError)},
      {"Embree reference", image::toneMap(reference.image, output.toneMap), "ray traced, 1 bounce"},
      {"exact - reference", image::makeDiffImage(exact.image, reference.image, compare),
       "grey: off the reflector\nteal: 2/255, yellow: 4/255+"},
      {"envmap - reference", image::makeDiffImage(envmap.image, reference.image, compare),
       "grey: off the reflector\nteal: 2/255, yellow: 4/255+"},
      {"box-projected - reference", image::makeDiffImage(parallax.image, reference.image, compare),
       "grey: off the reflector\nteal: 2/255, yellow: 4/255+"},
      {"solver iterations", image::toneMap(iterations, {0.0f, image::ToneCurve::Clamp}),
       "per reflected vertex\nblue 1 .. red " + std::to_string(exactOptions.solver.maxIterations)},
  };
  image::writePng(output.imagePath, composeSheet(panels, 4));
  std::printf("wrote %s\n", output.imagePath.c_str());
}

}  // namespace spec::cli
