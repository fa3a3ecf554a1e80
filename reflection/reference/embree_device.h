#pragma once
// An owned Embree device whose error callback records the first error, so
// callers turn Embree failures into a spec::Error after each operation
// instead of printing or aborting inside Embree.
#include <memory>
#include <mutex>
#include <string>

#include <embree3/rtcore.h>

namespace spec::reference {

class EmbreeDevice {
 public:
  // threads: Embree's worker threads for building; 0 lets Embree use all cores.
  explicit EmbreeDevice(int threads);
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice handle() const { return device_; }

  // Throws spec::Error("embree: <operation>: <message>") if Embree reported an
  // error since the last check.
  void check(const std::string& operation) const;

 private:
  struct ErrorLog {
    std::mutex mutex;
    std::string first;  // empty: no error
  };
  static void onError(void* user, RTCError code, const char* message);

  std::unique_ptr<ErrorLog> errors_ = std::make_unique<ErrorLog>();
  RTCDevice device_ = nullptr;
};

}  // namespace spec::reference
