# The public host API (include/specular/reflections.h): the module recorded
# into a host engine's own Vulkan frame, on its device, with its geometry,
# targets, lights and shadow maps. Nothing here includes the renderer, and
# nothing needs Embree (mesh reflectors' cube maps are built on the GPU).
add_library(specular_reflections
  api_context.cpp
  api_errors.cpp
  api_objects.cpp
  api_pipelines.cpp
  cube_build.cpp
  distant_envmap.cpp
  edge_pass.cpp
  frame_plan.cpp
  frame_record.cpp
  frame_slot.cpp
  temporal_reuse.cpp
  host_instance.cpp
  own_shadows.cpp
  patch_pass.cpp
  patch_reach.cpp
  reflector_patches.cpp
  requirements.cpp
  second_images.cpp
)
target_include_directories(specular_reflections PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(specular_reflections
  PUBLIC Vulkan::Headers
  PRIVATE specular_solver_core specular_gpu specular_lighting specular_scene specular_shaders glm::glm)
