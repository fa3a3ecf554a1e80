specular_add_test(specular_render_tests
  SOURCES
    forward_culling_test.cpp
    frame_hooks_test.cpp
    instance_id_test.cpp
    known_answer_test.cpp
    render_fixture.cpp
    renderable_bounds_test.cpp
    scene_packing_test.cpp
    shadow_culling_test.cpp
    shadow_focus_test.cpp
    shadow_test.cpp
    texture_test.cpp
  LIBS specular_render specular_test_support specular_scene specular_image)

# Not a test: measures GPU time per pass on the built-in scene (see its header).
add_executable(specular_render_timing render_timing.cpp)
target_link_libraries(specular_render_timing PRIVATE specular_render specular_scene specular_gpu specular_image)
