specular_add_test(specular_base_tests
  SOURCES run_concurrently_test.cpp
)
