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
  sampler.cpp
  shader_module.cpp
  timestamps.cpp
  validation.cpp
)
target_link_libraries(specular_gpu PUBLIC specular_base Vulkan::Vulkan)
# Vulkan's C structs are filled as `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`
# with every other member zeroed, the API's own idiom; GCC's -Wextra warns on
# each. PUBLIC so every layer that writes Vulkan code uses the same idiom.
target_compile_options(specular_gpu PUBLIC -Wno-missing-field-initializers)
