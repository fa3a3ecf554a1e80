# The per-vertex reflection solver: the reflector model (closed form or cube
# map of r and grad r), the CPU twin of the compute shader, double-precision
# ground truth, and the GPU pass.
add_library(specular_solver
  cpu_solver.cpp
  gpu_solve.cpp
  ground_truth.cpp
  reflector_cube_map.cpp
  reflector_mesh_cube_map.cpp
  reflector_model.cpp
  scene_solve.cpp
  solver_options.cpp
  solver_pass.cpp
  triangle_bvh.cpp
)
target_link_libraries(specular_solver
  PUBLIC specular_scene specular_reflector_shape specular_shader_shared specular_gpu
  PRIVATE specular_shaders
)
