# engine/render as one host of the public reflection API: what any engine does
# to use the module, in a library the tool, tests and benchmarks share.
add_library(specular_render_host render_host.cpp reflector_setup.cpp)
target_include_directories(specular_render_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(specular_render_host
  PUBLIC specular_reflections specular_render specular_scene specular_gpu specular_solver
         specular_reflector_shape)

# The environment-map baseline, a host-side technique over engine/render: a
# cube map captured from each reflector's centre with the renderer, sampled on
# the reflector with the renderer's GpuScene.
add_library(specular_envmap cube_capture.cpp envmap_reflections.cpp)
target_link_libraries(specular_envmap
  PUBLIC specular_render_host specular_render specular_solver specular_reflector_shape specular_gpu
  PRIVATE specular_shaders)

# Render a scene by one method and read the picture back (the exact method
# through the public API), the world-vertex numbering of the solver's results
# and the iteration-count image: what the tool, the tests and the benchmarks call.
add_library(specular_reflection_frame reflection_frame.cpp world_vertices.cpp iteration_image.cpp)
target_link_libraries(specular_reflection_frame
  PUBLIC specular_envmap specular_render_host specular_render specular_solver specular_gpu
         specular_image)
