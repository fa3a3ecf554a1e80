#pragma once
// The minimal "host engine" integration of the exact reflection method: a host
// with its own Vulkan instance, device, queue, command pool, command buffer,
// fence and readback buffer hands them to the module and gets the module's
// passes recorded into its own frame. Everything the host creates it destroys,
// after the module's objects. See samples/integration/README.md.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/gpu/timestamps.h"
#include "engine/image/image.h"
#include "engine/scene/scene.h"

namespace spec::integration {

struct HostOptions {
  uint32_t width = 256;
  uint32_t height = 256;
  bool validation = false;  // VK_LAYER_KHRONOS_validation + the host's own messenger
};

struct HostFrame {
  image::ImageRGBA image;             // linear radiance, row 0 at the top
  std::vector<uint32_t> instanceIds;  // instance index + 1 per pixel, 0: background
  std::vector<gpu::PassTime> passTimes;  // the renderer's passes, then the method's own
  std::string deviceName;
  // Warnings and errors the host's messenger saw, from vkCreateInstance to
  // vkDestroyInstance (so objects leaked at vkDestroyDevice are in here).
  std::vector<std::string> validationMessages;
};

// Renders one frame of `scene` from `camera` with exact reflections on every
// reflector (the module's default setups), on a device the host creates with
// raw Vulkan, then tears everything down. Throws spec::Error for bad input or
// when no device has what the module needs.
HostFrame renderInHostEngine(const scene::Scene& scene, const scene::Camera& camera,
                             const HostOptions& options);

}  // namespace spec::integration
