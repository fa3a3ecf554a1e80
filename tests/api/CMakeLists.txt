# The public host API (include/specular/reflections.h) through engine/render
# as its host (samples/host): requirements, misuse, pictures against the
# tool's renderer and the Embree reference, frames in flight, formats.
specular_add_test(specular_api_tests
  SOURCES
    api_frame_test.cpp
    api_memory_host.cpp
    api_memory_test.cpp
    api_mesh_reflector_test.cpp
    api_host_shadows_test.cpp
    api_own_shadows_test.cpp
    api_patch_culling_test.cpp
    patch_start_test.cpp
    patch_split_support.cpp
    composite_test.cpp
    api_pass_recorded_test.cpp
    api_requirements_test.cpp
    api_several_reflections_test.cpp
    api_crease_test.cpp
    api_skip_rules_test.cpp
    api_skip_rect_test.cpp
    api_skip_distant_test.cpp
    api_test_host.cpp
    api_temporal_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/passes/passes_scenes.cpp
  LIBS specular_render_host specular_reflection_frame specular_reference specular_image specular_bench_suite
       specular_test_support
)
target_include_directories(specular_api_tests PRIVATE ${PROJECT_SOURCE_DIR})

# Function loading through the host's vkGetInstanceProcAddr: the integration
# host (libvulkan's prototypes, the shared library as installed) hands the
# module counting wrappers. Its own binary: the engine's hosts above call
# Vulkan through engine/gpu's function pointers, which must not meet
# libvulkan's prototypes in one program.
specular_add_test(specular_api_loader_tests
  SOURCES api_loader_test.cpp
  LIBS specular_integration_host
)
target_include_directories(specular_api_loader_tests PRIVATE ${PROJECT_SOURCE_DIR})
