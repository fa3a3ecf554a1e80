# The sample game scene (built in code) and what animates it through
# engine/render and the public API; the `specular demo` command renders it.
add_library(specular_demo demo_scene.cpp demo_meshes.cpp scene_animation.cpp demo_renderer.cpp orbit_camera.cpp)
target_include_directories(specular_demo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(specular_demo
  PUBLIC specular_reflection_frame specular_render_host specular_render specular_scene specular_gpu
         specular_solver specular_reflector_shape specular_reference specular_image)

# build/bin/specular_demo_timing: the exact method over the demo's path with
# and without temporal reuse, in turn in one process (README, "The demo").
add_executable(specular_demo_timing demo_timing.cpp)
target_link_libraries(specular_demo_timing PRIVATE specular_demo specular_gpu)

# `specular demo --window`: the demo live in a GLFW window, its own executable
# so that the headless tool needs neither GLFW nor a display. Built whenever
# GLFW is installed (setup.sh installs libglfw3-dev), so CI compiles it.
pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
if(GLFW_FOUND)
  set(cli ${PROJECT_SOURCE_DIR}/samples/specular)
  add_executable(specular_demo_window window/demo_window.cpp ${cli}/demo_window_options.cpp
                 ${cli}/arguments.cpp ${cli}/solver_arguments.cpp ${cli}/gpu_session.cpp)
  target_link_libraries(specular_demo_window PRIVATE specular_demo specular_gpu specular_image PkgConfig::GLFW)
else()
  message(STATUS "GLFW (libglfw3-dev) not found: specular_demo_window is not built")
endif()
