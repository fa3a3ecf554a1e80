# The forward renderer: scene upload, shadow maps, the lit forward pass and the
# frame API with host hooks. Uses engine/gpu; knows nothing of reflection/.
add_library(specular_render
  forward_pass.cpp
  frame_readback.cpp
  frame_targets.cpp
  gpu_scene.cpp
  renderer.cpp
  scene_packing.cpp
  shadow_pass.cpp
)
target_link_libraries(specular_render
  PUBLIC specular_base specular_gpu specular_lighting specular_scene specular_image specular_shader_shared
  PRIVATE specular_shaders)
