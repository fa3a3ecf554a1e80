# filled in by the tests/reflection work
add_subdirectory(solver)     # specular_solver_tests
add_subdirectory(robustness) # specular_robustness_tests
