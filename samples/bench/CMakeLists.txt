# build/bin/specular_bench: Google Benchmark of the reflection solver, the CPU
# twin per vertex and the GPU dispatch (timestamps and wall time).
add_executable(specular_bench
  solver_bench.cpp
  bench_cloud.cpp
)
target_link_libraries(specular_bench PRIVATE specular_solver specular_gpu benchmark::benchmark)
