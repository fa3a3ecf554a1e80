# The paper's reflection passes (back-face depth, stencil mask, the reflected
# scene, composite) recorded as a frame hook, the host-facing API that renders
# a scene by a reflection method, and the iteration-count image.
add_library(specular_reflection_passes
  exact_pipelines.cpp
  exact_record.cpp
  exact_reflections.cpp
  iteration_image.cpp
  reflection_frame.cpp
  world_vertices.cpp
)
target_link_libraries(specular_reflection_passes
  PUBLIC specular_envmap specular_render specular_solver specular_gpu specular_image
  PRIVATE specular_shaders Threads::Threads)
