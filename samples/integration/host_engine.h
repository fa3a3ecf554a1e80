#pragma once
// The integration host: its own Vulkan device, geometry, forward pass and two
// frames in flight, with the reflection module recorded into each frame
// through the public API. It draws the moving scene (moving_scene.h) frame by
// frame and returns the frames it was asked to keep.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

namespace spec::integration {

struct HostOptions {
  uint32_t width = 256;
  uint32_t height = 256;
  uint32_t frames = 60;            // animation frames drawn, from 0
  uint32_t framesInFlight = 2;
  std::vector<uint32_t> keep;      // frames whose colour is returned
  bool reflections = true;         // false: the host's own pass alone
  bool still = false;              // every frame draws frame 0's scene (timing baseline)
  bool validation = false;         // the validation layer + synchronization validation
  // What the module loads its functions through (null: the loader's
  // vkGetInstanceProcAddr / vkGetDeviceProcAddr), e.g. a test's wrappers.
  PFN_vkGetInstanceProcAddr moduleGetInstanceProcAddr = nullptr;
  PFN_vkGetDeviceProcAddr moduleGetDeviceProcAddr = nullptr;
};

struct KeptFrame {
  uint32_t frame = 0;
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::vec4> pixels;  // linear radiance (from RGBA16F), row 0 at the top
};

struct HostRun {
  std::string deviceName;
  std::vector<KeptFrame> frames;  // in the order drawn
  double milliseconds = 0.0;      // wall time of the frame loop (CPU and GPU)
  // Every warning and error the host's messenger saw from vkCreateInstance to
  // vkDestroyInstance (leaks reported at vkDestroyDevice included), and the
  // module's logged warnings and errors.
  std::vector<std::string> messages;
};

// Throws std::runtime_error for a failed Vulkan or module call, a device that
// lacks what the host and the module need, or bad options.
HostRun runHost(const HostOptions& options);

}  // namespace spec::integration
