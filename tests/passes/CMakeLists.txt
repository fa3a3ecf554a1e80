# The reflection passes and the environment map: unit tests of their CPU
# parts, and image-diff tests against the Embree reference on lavapipe.
specular_add_test(specular_passes_tests
  SOURCES
    gpu_passes_test.cpp
    image_diff_test.cpp
    edges_test.cpp
    pass_guard_test.cpp
    passes_unit_test.cpp
    second_image_test.cpp
    passes_scenes.cpp
    pixel_masks.cpp
    reference_image.cpp
    tolerances.cpp
  LIBS specular_reflection_frame specular_reference specular_image specular_test_support
       nlohmann_json::nlohmann_json
)
target_include_directories(specular_passes_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(specular_passes_tests PRIVATE
  SPECULAR_PASSES_TOLERANCES="${CMAKE_CURRENT_SOURCE_DIR}/tolerances.json")

# Not a test: median frame time of each method on the built-in scene (and the bowl).
add_executable(specular_passes_timing frame_timing.cpp passes_scenes.cpp)
target_include_directories(specular_passes_timing PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(specular_passes_timing PRIVATE specular_reflection_frame specular_scene)

# Not a test: the edge-pass figures' images for an outside metric.
add_executable(specular_passes_images scene_images.cpp passes_scenes.cpp)
target_include_directories(specular_passes_images PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(specular_passes_images PRIVATE specular_reflection_frame specular_reference specular_scene)
