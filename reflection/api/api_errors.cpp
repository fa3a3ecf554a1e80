#include "reflection/api/api_errors.h"

#include <cstring>
#include <new>

#include "engine/base/error.h"

namespace spec::reflection::api {

void apiFail(SpecularResult result, const std::string& message) {
  throw ApiError{result, message};
}

namespace {

SpecularResult resultOfError(const std::string& message) {
  if (message.find("VK_ERROR_OUT_OF_DEVICE_MEMORY") != std::string::npos)
    return SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY;
  if (message.find("VK_ERROR_OUT_OF_HOST_MEMORY") != std::string::npos)
    return SPECULAR_ERROR_OUT_OF_HOST_MEMORY;
  if (message.find(" failed with ") != std::string::npos) return SPECULAR_ERROR_VULKAN;
  if (message.find("not star-shaped") != std::string::npos ||
      message.find("misses the mesh") != std::string::npos)
    return SPECULAR_ERROR_NOT_STAR_SHAPED;
  return SPECULAR_ERROR_INVALID_ARGUMENT;
}

}  // namespace

SpecularResult guarded(PFN_specularLog log, void* userData, const char* call,
                       const std::function<void()>& body) {
  SpecularResult result = SPECULAR_SUCCESS;
  std::string message;
  try {
    body();
  } catch (const ApiError& error) {
    result = error.result;
    message = error.message;
  } catch (const Error& error) {
    message = error.what();
    result = resultOfError(message);
  } catch (const std::bad_alloc&) {
    result = SPECULAR_ERROR_OUT_OF_HOST_MEMORY;
    message = "out of host memory";
  } catch (const std::exception& error) {
    result = SPECULAR_ERROR_INTERNAL;
    message = error.what();
  } catch (...) {
    result = SPECULAR_ERROR_INTERNAL;
    message = "unknown failure";
  }
  if (result != SPECULAR_SUCCESS && log) {
    const std::string line = std::string(call) + ": " + message;
    log(SPECULAR_LOG_ERROR, line.c_str(), userData);
  }
  return result;
}

void allocating(const std::string& what, const std::function<void()>& allocate) {
  try {
    allocate();
  } catch (const Error& error) {
    const std::string message = error.what();
    if (message.find("VK_ERROR_OUT_OF_DEVICE_MEMORY") == std::string::npos) throw;
    apiFail(SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY, what + ": " + message);
  }
}

void checkStruct(const void* desc, SpecularStructType type, uint32_t minimumSize, const char* name) {
  if (!desc) apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, std::string(name) + " is null");
  struct Head {
    SpecularStructType sType;
    uint32_t structSize;
  };
  Head head;
  std::memcpy(&head, desc, sizeof(head));
  if (head.sType != type)
    apiFail(SPECULAR_ERROR_STRUCT_VERSION, std::string(name) + ".sType is " +
                                               std::to_string(int(head.sType)) + ", expected " +
                                               std::to_string(int(type)));
  if (head.structSize < minimumSize)
    apiFail(SPECULAR_ERROR_STRUCT_VERSION,
            std::string(name) + ".structSize " + std::to_string(head.structSize) +
                " is smaller than this library's " + std::to_string(minimumSize));
}

}  // namespace spec::reflection::api
