# The sample game scene (built in code) and what animates it through
# engine/render and the public API; the `specular demo` command renders it.
add_library(specular_demo demo_scene.cpp demo_meshes.cpp scene_animation.cpp demo_renderer.cpp)
target_include_directories(specular_demo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(specular_demo
  PUBLIC specular_reflection_frame specular_render_host specular_render specular_scene specular_gpu
         specular_solver specular_reflector_shape specular_reference specular_image)
