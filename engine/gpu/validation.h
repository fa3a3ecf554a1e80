#pragma once
// The validation layer's messages of severity warning or error, collected by
// the debug messenger so a test can fail on them. Messages are also printed to
// stderr as they arrive, so a host sees them in order with its own output.
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

struct ValidationMessage {
  VkDebugUtilsMessageSeverityFlagBitsEXT severity;
  std::string text;  // "<message id name>: <message>"
};

// Written by the messenger callback, which the layer may call from any thread
// that makes a Vulkan call: hence the mutex.
struct ValidationLog {
  mutable std::mutex mutex;
  std::vector<ValidationMessage> messages;
};

// The create info for a messenger that records warnings and errors into `log`.
// Chained into VkInstanceCreateInfo as well, so instance creation and
// destruction are covered too.
VkDebugUtilsMessengerCreateInfoEXT validationMessengerInfo(ValidationLog* log);

// True when the Khronos validation layer is installed.
bool validationLayerAvailable();

}  // namespace spec::gpu
