# build/bin/specular_bench: Google Benchmark of the reflection solver, the CPU
# twin per vertex and the GPU dispatch (timestamps and wall time).
add_executable(specular_bench
  solver_bench.cpp
  bench_cloud.cpp
)
target_link_libraries(specular_bench PRIVATE specular_solver specular_gpu benchmark::benchmark)

# build/bin/specular_api_timing: the exact method's frame time through the
# public API, one and two frames in flight, objects still and moving.
add_executable(specular_api_timing api_frame_timing.cpp)
target_link_libraries(specular_api_timing PRIVATE specular_render_host specular_scene specular_gpu)
target_include_directories(specular_api_timing PRIVATE ${PROJECT_SOURCE_DIR})
