# The per-vertex reflection solver: the reflector model (closed form or cube
# map of r and grad r), the CPU twin of the compute shader, double-precision
# ground truth, and the GPU pass.
# specular_solver_core is the part the real-time host API needs, without Embree.
add_library(specular_solver_core
  reflector_cube_map.cpp
  reflector_model.cpp
  solver_options.cpp
  solver_pass.cpp
  triangle_bvh.cpp  # CPU rays against a mesh (the star-shape check, the CPU cube builder): no Embree
)
target_link_libraries(specular_solver_core
  PUBLIC specular_scene specular_reflector_shape specular_shader_shared specular_gpu
  PRIVATE specular_shaders
)
add_library(specular_solver
  cpu_solver.cpp
  gpu_solve.cpp
  ground_truth.cpp
  reflector_mesh_cube_map.cpp
  scene_solve.cpp
)
target_link_libraries(specular_solver
  PUBLIC specular_solver_core specular_scene specular_reflector_shape specular_shader_shared specular_gpu
  PRIVATE specular_shaders
)
