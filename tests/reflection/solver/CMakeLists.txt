specular_add_test(specular_solver_tests
  SOURCES
    accuracy_test.cpp
    concave_test.cpp
    cube_map_test.cpp
    far_from_origin_test.cpp
    scene_solve_test.cpp
    second_image_test.cpp
    shadow_exit_test.cpp
    sphere_lens_test.cpp
    sphere_shadow_test.cpp
    solver_pass_test.cpp
    stress_test.cpp
    triangle_bvh_test.cpp
    vertex_clouds.cpp
  LIBS specular_solver specular_test_support
)
