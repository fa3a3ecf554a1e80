#include "reflection/reference/embree_device.h"

#include "engine/base/error.h"

namespace spec::reference {
namespace {

const char* errorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "error";
}

}  // namespace

EmbreeDevice::EmbreeDevice(int threads) {
  const std::string config = threads > 0 ? "threads=" + std::to_string(threads) : "";
  device_ = rtcNewDevice(config.c_str());
  if (!device_)
    fail("embree", std::string("cannot create a device: ") + errorName(rtcGetDeviceError(nullptr)));
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::onError, errors_.get());
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

void EmbreeDevice::onError(void* user, RTCError code, const char* message) {
  ErrorLog& log = *static_cast<ErrorLog*>(user);
  std::lock_guard<std::mutex> lock(log.mutex);
  if (!log.first.empty()) return;  // keep the first: later ones are usually its consequences
  log.first = errorName(code);
  if (message) log.first += std::string(" (") + message + ")";
}

void EmbreeDevice::check(const std::string& operation) const {
  std::lock_guard<std::mutex> lock(errors_->mutex);
  if (!errors_->first.empty()) {
    const std::string message = errors_->first;
    errors_->first.clear();
    fail("embree", operation + ": " + message);
  }
}

}  // namespace spec::reference
