# The demo scene (samples/demo): its pose per frame without a device, and its
# frames by every method on lavapipe with validation.
specular_add_test(specular_demo_scene_tests
  SOURCES demo_scene_test.cpp
  LIBS specular_demo specular_scene specular_reflector_shape)

specular_add_test(specular_demo_frame_tests
  SOURCES demo_frame_test.cpp
  LIBS specular_demo specular_image specular_test_support)

# `specular demo` as a user runs it.
specular_add_test(specular_demo_cli_tests
  SOURCES demo_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/samples/cli_runner.cpp
  LIBS specular_image specular_scene)
target_compile_definitions(specular_demo_cli_tests PRIVATE SPECULAR_CLI_PATH="$<TARGET_FILE:specular>")
add_dependencies(specular_demo_cli_tests specular)
if(TARGET specular_demo_window)
  target_compile_definitions(specular_demo_cli_tests PRIVATE
    SPECULAR_DEMO_WINDOW_PATH="$<TARGET_FILE:specular_demo_window>")
endif()

# Warm start and static reuse on the demo's path.
specular_add_test(specular_demo_temporal_tests
  SOURCES demo_temporal_test.cpp
  LIBS specular_demo specular_scene specular_test_support)

# Stability over a slow camera move along the demo's path.
specular_add_test(specular_demo_stability_tests
  SOURCES demo_stability_test.cpp stationary_points.cpp
  LIBS specular_demo specular_scene specular_solver specular_test_support)
