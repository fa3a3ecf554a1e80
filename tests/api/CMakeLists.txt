# The public host API (include/specular/reflections.h) through engine/render
# as its host (samples/host): requirements, misuse, pictures against the
# tool's renderer and the Embree reference, frames in flight, formats.
specular_add_test(specular_api_tests
  SOURCES
    api_frame_test.cpp
    api_memory_host.cpp
    api_memory_test.cpp
    api_mesh_reflector_test.cpp
    composite_test.cpp
    api_requirements_test.cpp
    api_test_host.cpp
    api_temporal_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/passes/passes_scenes.cpp
  LIBS specular_render_host specular_reflection_frame specular_reference specular_image
       specular_test_support
)
target_include_directories(specular_api_tests PRIVATE ${PROJECT_SOURCE_DIR})
