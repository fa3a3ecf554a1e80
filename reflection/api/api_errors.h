#pragma once
// How the API turns internal failures into SpecularResult codes and one log
// line, so no exception crosses the C boundary. Internal to reflection/api.
#include <functional>
#include <string>

#include "specular/reflections.h"

namespace spec::reflection::api {

// Thrown inside the implementation for a failure with a specific code.
struct ApiError {
  SpecularResult result;
  std::string message;
};

[[noreturn]] void apiFail(SpecularResult result, const std::string& message);

// Runs `body`, mapping ApiError, spec::Error (a Vulkan call failure names its
// VkResult), std::bad_alloc and anything else to a result and a log line.
SpecularResult guarded(PFN_specularLog log, void* userData, const char* call,
                       const std::function<void()>& body);

// Runs `allocate`; a device-memory failure in it (the context's budget, or
// vkAllocateMemory's VK_ERROR_OUT_OF_DEVICE_MEMORY) becomes
// SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY with a message that starts with `what`
// (which names the resource and its size).
void allocating(const std::string& what, const std::function<void()>& allocate);

// Checks sType and structSize of a description struct.
void checkStruct(const void* desc, SpecularStructType type, uint32_t minimumSize, const char* name);

}  // namespace spec::reflection::api
