# libFuzzer targets (SPECULAR_FUZZ=ON, clang), run for a bounded time each by
# tests/fuzz/run_fuzzers.sh (`./setup.sh fuzz`), and the seed corpus generator.
add_library(specular_fuzz_input_file STATIC fuzz_input_file.cpp)
target_link_libraries(specular_fuzz_input_file PUBLIC specular_base)

set(SPECULAR_FUZZERS "")
# specular_add_fuzzer(<name> SOURCES ... LIBS ...): one libFuzzer binary in build/bin/.
function(specular_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} specular_base)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(SPECULAR_FUZZERS ${SPECULAR_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

specular_add_fuzzer(specular_fuzz_gltf SOURCES gltf_fuzzer.cpp LIBS specular_scene specular_fuzz_input_file)
target_compile_definitions(specular_fuzz_gltf PRIVATE SPECULAR_FUZZ_EXTENSION=".gltf")
specular_add_fuzzer(specular_fuzz_glb SOURCES gltf_fuzzer.cpp LIBS specular_scene specular_fuzz_input_file)
target_compile_definitions(specular_fuzz_glb PRIVATE SPECULAR_FUZZ_EXTENSION=".glb")
specular_add_fuzzer(specular_fuzz_exr SOURCES exr_fuzzer.cpp LIBS specular_image specular_fuzz_input_file)
specular_add_fuzzer(specular_fuzz_solver SOURCES solver_fuzzer.cpp LIBS specular_solver)
# The tool's parse layer is compiled into its executable only, so its sources
# are compiled here too.
set(cli ${PROJECT_SOURCE_DIR}/samples/specular)
specular_add_fuzzer(specular_fuzz_cli
  SOURCES cli_fuzzer.cpp ${cli}/arguments.cpp ${cli}/scene_options.cpp ${cli}/solver_arguments.cpp
          ${cli}/output_options.cpp ${cli}/output_paths.cpp
  LIBS specular_scene specular_image specular_solver)

add_executable(specular_fuzz_corpus make_corpus.cpp)
target_link_libraries(specular_fuzz_corpus PRIVATE specular_scene specular_image specular_base
                      OpenEXR::OpenEXR nlohmann_json::nlohmann_json)

# `cmake --build <dir> --target specular_fuzzers` builds only what the fuzz run needs.
add_custom_target(specular_fuzzers DEPENDS ${SPECULAR_FUZZERS} specular_fuzz_corpus)
