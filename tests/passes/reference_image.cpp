#include "tests/passes/reference_image.h"

namespace spec::passes_test {

reference::ReferenceResult referenceImage(const TestScene& t, uint32_t size) {
  reference::ReferenceOptions options;
  options.width = options.height = size;
  options.threads = 2;
  options.progress = false;
  options.instanceIds = true;
  return reference::renderReference(t.scene, t.camera, options);
}

}  // namespace spec::passes_test
