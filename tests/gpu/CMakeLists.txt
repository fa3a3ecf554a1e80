specular_add_test(specular_gpu_tests
  SOURCES
    buffer_test.cpp
    compute_test.cpp
    context_test.cpp
    graphics_test.cpp
    image_test.cpp
    memory_pool_test.cpp
    test_output_test.cpp
  LIBS specular_gpu specular_test_support specular_shaders
)

# Not a test: measures what a Context costs (see the file's comment).
add_executable(specular_gpu_context_benchmark context_benchmark.cpp)
target_link_libraries(specular_gpu_context_benchmark PRIVATE specular_gpu benchmark::benchmark)
