# The `specular` tool as a user runs it: exit codes, one-line errors, outputs.
specular_add_test(specular_cli_tests
  SOURCES cli_test.cpp cli_camera_test.cpp cli_output_test.cpp cli_runner.cpp
  LIBS specular_image specular_scene nlohmann_json::nlohmann_json)
target_compile_definitions(specular_cli_tests PRIVATE SPECULAR_CLI_PATH="$<TARGET_FILE:specular>")
add_dependencies(specular_cli_tests specular)

# The sources cite nothing outside the repository.
specular_add_test(specular_repository_text_tests SOURCES repository_text_test.cpp)

# `specular bench --quick`: the form of its outputs (not its speed), bad options.
specular_add_test(specular_cli_bench_tests
  SOURCES cli_bench_test.cpp cli_runner.cpp
  LIBS specular_image nlohmann_json::nlohmann_json)
target_compile_definitions(specular_cli_bench_tests PRIVATE SPECULAR_CLI_PATH="$<TARGET_FILE:specular>")
add_dependencies(specular_cli_bench_tests specular)
