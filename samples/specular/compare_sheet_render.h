#pragma once
// `specular render --compare`: renders the exact method, the environment map and
// the Embree reference of one view, measures both methods against the reference
// over the reflector, and writes the comparison sheet.
#include "engine/scene/scene.h"
#include "samples/host/reflection_frame.h"
#include "samples/specular/arguments.h"
#include "samples/specular/gpu_session.h"
#include "samples/specular/output_options.h"

namespace spec::cli {

void renderCompareSheet(const Arguments& args, GpuSession& gpu, const scene::Scene& scene,
                        const scene::Camera& camera, const reflection::ReflectionRenderOptions& options,
                        const OutputOptions& output);

}  // namespace spec::cli
