# The integration host (README.md here): a host engine with its own Vulkan
# code that uses the reflection module through include/specular/ only, and
# engine/scene for its scene data. A library, so tests/integration runs the
# very same host.
specular_add_shaders(specular_integration_shaders
  shaders/host_forward.vert
  shaders/host_forward.frag
  shaders/host_shadow.vert
)
add_library(specular_integration_host
  host_engine.cpp
  host_forward.cpp
  host_frames.cpp
  host_geometry.cpp
  host_memory.cpp
  host_pipeline.cpp
  host_reflections.cpp
  host_shadows.cpp
  host_vulkan.cpp
  moving_scene.cpp
)
target_link_libraries(specular_integration_host
  PUBLIC specular_scene SpecularReflections::reflections Vulkan::Vulkan
  PRIVATE specular_integration_shaders)
# Vulkan's C idiom `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};` zeroes the rest.
target_compile_options(specular_integration_host PRIVATE -Wno-missing-field-initializers)

add_executable(specular_integration_example main.cpp)
target_link_libraries(specular_integration_example PRIVATE specular_integration_host PkgConfig::STB)
