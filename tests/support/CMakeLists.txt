# Shared by every Vulkan test: the GpuTest fixture (validation on, fails on any
# warning or error) and the writer of images left behind by failing tests.
add_library(specular_test_support
  gpu_test.cpp
  test_output.cpp
)
target_link_libraries(specular_test_support
  PUBLIC specular_gpu specular_image specular_base GTest::gtest)
