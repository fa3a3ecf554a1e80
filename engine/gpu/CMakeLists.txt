# Vulkan 1.3 plumbing: context, memory by purpose, buffers, images, samplers,
# descriptors, shader modules, pipelines, barriers, commands, timestamps.
add_library(specular_gpu
  barriers.cpp
  buffer.cpp
  check.cpp
  commands.cpp
  context.cpp
  descriptors.cpp
  device_selection.cpp
  graphics_pipeline.cpp
  image.cpp
  image_transfer.cpp
  memory.cpp
  memory_pool.cpp
  pipeline.cpp
  rendering.cpp
  sampler.cpp
  shader_module.cpp
  timestamps.cpp
  validation.cpp
  vulkan_api.cpp
)
# Every Vulkan function is a volk function pointer (vulkan_api.h says how they
# are loaded); volk's one source is compiled here, so nothing links libvulkan:
# the project's contexts open it at run time, and the public API's library
# loads through the host's vkGetInstanceProcAddr. VK_NO_PROTOTYPES for every
# user, so no file can see the loader's prototypes, whichever header comes first.
find_path(VOLK_INCLUDE_DIR volk.h REQUIRED)
find_file(VOLK_SOURCE volk.c PATHS ${VOLK_INCLUDE_DIR} NO_DEFAULT_PATH REQUIRED)
target_sources(specular_gpu PRIVATE ${VOLK_SOURCE})
target_include_directories(specular_gpu SYSTEM PUBLIC ${VOLK_INCLUDE_DIR})
target_compile_definitions(specular_gpu PUBLIC VK_NO_PROTOTYPES)
target_link_libraries(specular_gpu PUBLIC specular_base Vulkan::Headers PRIVATE ${CMAKE_DL_LIBS})
# Vulkan's C structs are filled as `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`
# with every other member zeroed, the API's own idiom; GCC's -Wextra warns on
# each. PUBLIC so every layer that writes Vulkan code uses the same idiom.
target_compile_options(specular_gpu PUBLIC -Wno-missing-field-initializers)
