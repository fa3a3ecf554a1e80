#pragma once
// Moving a scene that engine/render uploaded as static: after the caller
// changed the scene's instance transforms and lights (a new pose), pushes them
// to the renderer's GpuScene (instance and light buffers, bounds), re-plans
// and redraws its shadow maps (and those of the environment map's face
// renderers), and hands the exact method's host the same matrices and lights
// through the public API's per-frame description, as a game would each frame.
// Meshes, materials and textures must be those the renderer was made with.
#include <vulkan/vulkan.h>

#include "samples/host/reflection_frame.h"

namespace spec::gpu {
struct Context;
}

namespace spec::demo {

// `renderer.scene` now holds the new pose. Submits and waits for the uploads.
// Throws spec::Error when the scene's shape changed (instance or light count).
void applyScenePose(const gpu::Context& ctx, VkCommandPool pool, reflection::ReflectionRenderer& renderer);

}  // namespace spec::demo
