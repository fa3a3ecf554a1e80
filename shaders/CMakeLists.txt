# Headers shared by GLSL and C++ (struct layouts, constants, the BRDF) live in
# shaders/shared/ and are included as "shared/<name>.h" from both sides.
add_library(specular_shader_shared INTERFACE)
target_include_directories(specular_shader_shared INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(specular_shader_shared INTERFACE glm::glm)

# Every shader of the project, one per line; embedded via <name_stage.spv.h>.
specular_add_shaders(specular_shaders
  fill_buffer.comp
)
target_link_libraries(specular_shaders INTERFACE specular_shader_shared)
