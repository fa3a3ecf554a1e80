// SpecularFrameDesc::passRecorded: the module names each pass as it records
// it, and a host may end, submit, wait for and begin the command buffer there
// (the benchmark's split frame, samples/bench/split_frame.h) with the frame
// still correct: no validation message, every pass timed once.
#include <gtest/gtest.h>

#include "samples/bench/split_frame.h"
#include "samples/host/reflection_frame.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::testing {
namespace {

class PassRecordedTest : public GpuTest {};

TEST_F(PassRecordedTest, EachPassIsNamedInOrderAndMayEndItsOwnSubmission) {
  const passes_test::TestScene t = passes_test::twoMirrorsScene();
  reflection::ReflectionRenderOptions options;
  options.width = options.height = 96;
  options.reflectors = t.reflectors;
  reflection::ReflectionRenderer r = reflection::createReflectionRenderer(ctx(), commandPool(), t.scene, options);
  const reflection::ReflectionFrame whole = reflection::renderReflectionFrame(ctx(), commandPool(), r, t.camera);
  ASSERT_EQ(r.exact.lastStats.reflectorsOnScreen, 2u);

  // Names only, in one submission.
  std::vector<std::string> names;
  r.exact.passRecorded = [](void* user, const char* pass, VkCommandBuffer) {
    static_cast<std::vector<std::string>*>(user)->push_back(pass);
  };
  r.exact.passRecordedUserData = &names;
  const reflection::ReflectionFrame named = reflection::renderReflectionFrame(ctx(), commandPool(), r, t.camera);
  r.exact.passRecorded = nullptr;
  EXPECT_EQ(names, (std::vector<std::string>{"solve", "compact", "back faces", "reflected scene", "composite",
                                             "back faces", "reflected scene", "composite"}));
  EXPECT_EQ(named.image.pixels, whole.image.pixels);

  // Split into waited submissions: each module pass timed once (summed over the reflectors).
  const std::vector<bench::PassWall> passes = bench::timeSplitFrame(ctx(), commandPool(), r, t.camera);
  std::vector<std::string> timed;
  for (const bench::PassWall& p : passes) {
    timed.push_back(p.name);
    EXPECT_GT(p.milliseconds, 0.0) << p.name;
  }
  EXPECT_EQ(timed, (std::vector<std::string>{"forward", "module solve", "module compact", "module back faces",
                                             "module reflected scene", "module composite", "module hand-back",
                                             "reflections", "readback"}));
  reflection::destroyReflectionRenderer(device(), r);
}

}  // namespace
}  // namespace spec::testing
