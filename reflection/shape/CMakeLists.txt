add_library(specular_reflector_shape
  ellipsoid_transform.cpp
  reflector_surface.cpp
)
target_link_libraries(specular_reflector_shape PUBLIC specular_scene)
