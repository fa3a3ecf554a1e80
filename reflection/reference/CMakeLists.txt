# The Embree CPU reference renderer: the ground truth every image of the
# project is compared with. Vulkan-free.
add_library(specular_reference
  analytic_geometry.cpp
  embree_device.cpp
  embree_scene.cpp
  parallel_tiles.cpp
  radiance_tracer.cpp
  reference_input.cpp
  reference_renderer.cpp
  texture_sampler.cpp
)
target_link_libraries(specular_reference
  PUBLIC specular_scene specular_shader_shared specular_reflector_shape embree
  PRIVATE Threads::Threads
)
