# Known-answer and contract tests of the Embree reference (no GPU needed).
# Registered from tests/reference/CMakeLists.txt.
specular_add_test(specular_reference_tests
  SOURCES
    direct_light_test.cpp
    embree_scene_test.cpp
    mirror_test.cpp
    numeric_range_test.cpp
    renderer_test.cpp
    failure_images.cpp
    pixel_checks.cpp
    test_scenes.cpp
  LIBS specular_reference specular_image
)

# Not a test: prints the frame time at 512x512 on the built-in scene.
add_executable(specular_reference_timing reference_timing.cpp)
target_link_libraries(specular_reference_timing PRIVATE specular_reference specular_image)

# Raster against reference: needs Vulkan (lavapipe), so it is its own binary
# and the known-answer tests above stay Vulkan-free.
specular_add_test(specular_reference_raster_tests
  SOURCES
    raster_vs_reference_test.cpp
    failure_images.cpp
    test_scenes.cpp
  LIBS specular_reference specular_render specular_image specular_test_support
)
