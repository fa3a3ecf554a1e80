#pragma once
// The ways `specular render` makes a picture, each returning the image, the
// instance seen per pixel and what it cost.
#include <vector>

#include "engine/gpu/timestamps.h"
#include "engine/image/image.h"
#include "engine/scene/scene.h"
#include "samples/host/reflection_frame.h"
#include "samples/specular/arguments.h"
#include "samples/specular/gpu_session.h"

namespace spec::cli {

struct RenderOutput {
  image::ImageRGBA image;
  std::vector<uint32_t> instanceIds;  // instance index + 1, 0: background
  std::vector<reflection::ReflectorSolve> solves;  // exact method only
};

// Rasterizer with reflections by `method` (exact, envmap, none); prints the GPU
// time of each pass and the frame's wall time.
RenderOutput renderRaster(GpuSession& gpu, const scene::Scene& scene, const scene::Camera& camera,
                          const reflection::ReflectionRenderOptions& options);

// The Embree reference (--bounces, --threads); prints its build and frame time.
RenderOutput renderEmbree(const Arguments& args, const scene::Scene& scene, const scene::Camera& camera,
                          uint32_t width, uint32_t height);

}  // namespace spec::cli
