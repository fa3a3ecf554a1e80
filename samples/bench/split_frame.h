#pragma once
// One frame of a ReflectionRenderer with every pass in a submission of its own
// (forward, the method's reflections, readback), each timed by the wall clock
// around submit and wait. On lavapipe a timestamp pair inside one submission
// does not bound a pass: compute runs on the submitting thread while
// timestamps are taken in the rasterizer's queue, so a 26 ms solve read
// 0.2 ms (measured 2026-12-15). The waited submissions cost a little
// overlap between passes, so their sum exceeds the one-submission frame's
// wall time a little; the frame's own time is measured separately. The
// exact method's module splits its own passes too (SpecularFrameDesc::
// passRecorded): "module solve", "module compact", "module back faces",
// "module reflected scene", "module composite", "module hand-back", each a
// sum over the reflectors; "reflections" is their total, so a total over
// forward, reflections and readback counts every pass once.
#include <map>
#include <string>
#include <vector>

#include "engine/scene/scene.h"
#include "samples/host/reflection_frame.h"

namespace spec::bench {

struct PassWall {
  std::string name;  // "forward", "reflections", "readback"
  double milliseconds = 0.0;
};

// The shadow maps are static (RendererOptions): they must have been drawn by
// an earlier frame of `renderer` (a warm-up renderReflectionFrame).
std::vector<PassWall> timeSplitFrame(const gpu::Context& ctx, VkCommandPool pool,
                                     reflection::ReflectionRenderer& renderer, const scene::Camera& camera);

// One rasterized variant of a comparison: its renderer, and its samples per
// figure ("wall": the one-submission frame; "pass <name>": each PassWall).
struct GpuVariant {
  std::string name;
  reflection::ReflectionRenderOptions options;
  reflection::ReflectionRenderer renderer;
  reflection::ReflectionFrame first;  // the warm-up frame (image error)
  std::map<std::string, std::vector<double>> samples;
};

// Creates every variant, renders its warm-up frame, then takes `repeats`
// rounds, each variant in turn: the one-submission frame, then the split
// one. Destroys the renderers at the end (`first` stays).
void measureVariants(const gpu::Context& ctx, VkCommandPool pool, const scene::Scene& scene,
                     const scene::Camera& camera, int repeats, std::vector<GpuVariant>& variants);

// The median of one figure's samples; 0 for a figure never sampled.
double medianOf(const GpuVariant& variant, const std::string& key);

}  // namespace spec::bench
