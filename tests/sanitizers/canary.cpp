// specular_sanitizer_canary MODE: commits one defect of the kind the sanitizer
// build must catch, so ctest can check that each is reported and fatal there
// (tests/sanitizers/CMakeLists.txt). Prints "survived" if the program goes on
// past the defect, which -fno-sanitize-recover must prevent.
#include <dlfcn.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace {

volatile int sink;
int* volatile leaked;

int survived() {
  std::puts("survived");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const char* mode = argc > 1 ? argv[1] : "";
  if (std::strcmp(mode, "heap-overflow") == 0) {
    std::vector<int> values(4);
    volatile size_t past = values.size();
    sink = values.data()[past];
    return survived();
  }
  if (std::strcmp(mode, "signed-overflow") == 0) {
    volatile int largest = INT_MAX;
    sink = largest + 1;
    return survived();
  }
  if (std::strcmp(mode, "float-cast") == 0) {
    volatile float notANumber = NAN;
    sink = int(notANumber);
    return survived();
  }
  if (std::strcmp(mode, "leak") == 0) {
    leaked = new int[25];
    leaked = nullptr;
    return 0;  // LeakSanitizer reports at exit
  }
  if (std::strcmp(mode, "dlclose") == 0) {
    // The run preloads a no-op dlclose, so a library stays loaded after it.
    void* library = dlopen("libvulkan.so.1", RTLD_NOW);
    if (!library) return std::printf("cannot load libvulkan.so.1: %s\n", dlerror()), 1;
    dlclose(library);
    const bool loaded = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_NOLOAD) != nullptr;
    std::puts(loaded ? "still loaded after dlclose" : "unloaded by dlclose");
    return loaded ? 0 : 1;
  }
  std::fprintf(stderr, "usage: specular_sanitizer_canary heap-overflow|signed-overflow|float-cast|leak|dlclose\n");
  return 2;
}
