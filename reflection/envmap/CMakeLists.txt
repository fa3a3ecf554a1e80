# The environment-map baseline: a cube map captured from each reflector's
# centre with the engine's renderer, sampled on the reflector. Also the
# per-reflector setup and on-screen test that both reflection methods use.
add_library(specular_envmap
  cube_capture.cpp
  envmap_reflections.cpp
  reflector_setup.cpp
)
target_link_libraries(specular_envmap
  PUBLIC specular_render specular_solver specular_reflector_shape specular_gpu
  PRIVATE specular_shaders)
