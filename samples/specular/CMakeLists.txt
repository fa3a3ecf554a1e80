# The `specular` command-line tool: build/bin/specular.
add_executable(specular
  main.cpp
  arguments.cpp
  scene_options.cpp
  solver_arguments.cpp
  output_options.cpp
  output_paths.cpp
  gpu_session.cpp
  render_methods.cpp
  render_command.cpp
  compare_sheet.cpp
  compare_sheet_render.cpp
  sheet_text.cpp
  solve_command.cpp
  compare_command.cpp
  bench_command.cpp
  bench_plots.cpp
  demo_command.cpp
  demo_outputs.cpp
  demo_window_options.cpp
)
target_link_libraries(specular PRIVATE
  specular_scene specular_image specular_gpu specular_render specular_reference specular_solver
  specular_reflection_frame specular_envmap specular_bench_suite specular_demo PkgConfig::STB)
# `specular demo --window` starts specular_demo_window from the same folder.
if(TARGET specular_demo_window)
  add_dependencies(specular specular_demo_window)
endif()
