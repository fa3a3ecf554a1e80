# The `specular bench` suite (time against error, per-pass cost, scaling,
# skipping rules on and off): a library the tool links.
add_library(specular_bench_suite STATIC
  bench_cloud.cpp
  bench_results.cpp
  bench_scenes.cpp
  bench_stats.cpp
  bench_suite.cpp
  cloud_solve.cpp
  image_error.cpp
  split_frame.cpp
)
target_link_libraries(specular_bench_suite PUBLIC
  specular_reflection_frame specular_reference specular_solver specular_scene specular_image specular_gpu
  nlohmann_json::nlohmann_json)
target_include_directories(specular_bench_suite PUBLIC ${PROJECT_SOURCE_DIR})

# build/bin/specular_bench: Google Benchmark of the reflection solver, the CPU
# twin per vertex and the GPU dispatch (timestamps and wall time).
add_executable(specular_bench solver_bench.cpp)
target_link_libraries(specular_bench PRIVATE specular_bench_suite benchmark::benchmark)

# build/bin/specular_api_timing: the exact method's frame time through the
# public API, one and two frames in flight, objects still and moving.
add_executable(specular_api_timing api_frame_timing.cpp)
target_link_libraries(specular_api_timing PRIVATE specular_render_host specular_scene specular_gpu)
target_include_directories(specular_api_timing PRIVATE ${PROJECT_SOURCE_DIR})

# build/bin/specular_skip_rules_timing: SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT
# and SPECULAR_SKIP_DISTANT_BY_ENVMAP on and off, and exact / none, on the
# scaling scenes where they have work to skip; SPECULAR_SKIP_PATCH_UNREACHABLE
# on and off on the built-in scene with every reflection.
add_executable(specular_skip_rules_timing skip_rules_timing.cpp)
target_link_libraries(specular_skip_rules_timing PRIVATE specular_bench_suite)
