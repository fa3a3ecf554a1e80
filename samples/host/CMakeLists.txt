# engine/render as one host of the public reflection API: what any engine does
# to use the module, in a library the tool, tests and benchmarks share.
add_library(specular_render_host render_host.cpp)
target_include_directories(specular_render_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(specular_render_host
  PUBLIC specular_reflections specular_render specular_scene specular_gpu
  PRIVATE specular_reflector_shape)
