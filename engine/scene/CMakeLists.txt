add_library(specular_scene
  camera.cpp
)
target_link_libraries(specular_scene PUBLIC specular_base glm::glm)
