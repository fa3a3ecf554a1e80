# Whole renders at the numerical edges (hardening issue): the environment map's
# parallax box on an open scene, and the exact method on a triangle touching
# its mirror, each against the Embree reference. Needs Vulkan (lavapipe).
specular_add_test(specular_robustness_tests
  SOURCES
    parallax_test.cpp
    touching_triangle_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/passes/passes_scenes.cpp
  LIBS specular_reflection_frame specular_reference specular_image specular_test_support
)
target_include_directories(specular_robustness_tests PRIVATE ${PROJECT_SOURCE_DIR})
