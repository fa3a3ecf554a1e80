# A host engine with its own Vulkan device that records the exact reflection
# passes into its own frame: build/bin/specular_integration_example. The host
# code is a library so tests/integration runs the very same code.
add_library(specular_integration_host host_integration.cpp)
target_link_libraries(specular_integration_host
  PUBLIC specular_scene specular_image specular_gpu
  PRIVATE specular_render specular_reflection_passes Vulkan::Vulkan)

add_executable(specular_integration_example main.cpp)
target_link_libraries(specular_integration_example PRIVATE specular_integration_host specular_scene
                      specular_image)
