# Headers shared by GLSL and C++ (struct layouts, constants, the BRDF) live in
# shaders/shared/ and are included as "shared/<name>.h" from both sides.
add_library(specular_shader_shared INTERFACE)
target_include_directories(specular_shader_shared INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(specular_shader_shared INTERFACE glm::glm)

# Every shader of the project, one per line; embedded via <name_stage.spv.h>.
specular_add_shaders(specular_shaders
  solver_analytic.comp
  solver_cube_map.comp
  fill_buffer.comp
  gpu_test_position.vert
  gpu_test_color.frag
  shadow_depth.vert
  forward_lit.vert
  forward_lit.frag
  reflection_fullscreen.vert
  reflector_surface.vert
  envmap_reflection.frag
  host/host_cube_raster.vert
  host/host_cube_raster.frag
  host/host_patches.comp
  host/host_transform.comp
  host/host_results_to_world.comp
  host/host_compact.comp
  host/host_edges_analytic.comp
  host/host_edges_classify.comp
  host/host_edges_cube.comp
  host/host_edges_patch.comp
  host/host_reflector.vert
  host/host_mask_id.frag
  host/host_mask_depth.frag
  host/host_reflected.vert
  host/host_reflected_edges.vert
  host/host_reflected.frag
  host/host_composite.frag
  host/host_distant_capture.frag
  host/host_distant_env.frag
  host/host_distant_env.vert
  host/host_shadow_depth.vert
)
target_link_libraries(specular_shaders INTERFACE specular_shader_shared)
