#pragma once
// The Embree reference of a test scene as the image tests compare with it:
// square, on two threads, no progress bar, with the per-pixel instance ids.
#include <cstdint>

#include "reflection/reference/reference_renderer.h"
#include "tests/passes/passes_scenes.h"

namespace spec::passes_test {

reference::ReferenceResult referenceImage(const TestScene& t, uint32_t size);

}  // namespace spec::passes_test
