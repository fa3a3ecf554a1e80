include(GoogleTest)

# Vulkan tests run on lavapipe unless SPECULAR_TEST_ICD names another driver
# manifest (an empty value lets the loader choose), so CI is reproducible.
set(SPECULAR_TEST_ICD "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json" CACHE STRING
    "Vulkan ICD manifest the tests run on (empty: the loader's choice)")

# `cmake --build <dir> --target specular_tests` builds what ctest runs and no
# benchmark or timing tool (the sanitizer build uses it).
add_custom_target(specular_tests)

# specular_add_test(<name> SOURCES ... LIBS ...): one GoogleTest binary whose
# tests ctest lists one by one. Test data written on failure goes to
# ${CMAKE_BINARY_DIR}/test-output/<name>/.
function(specular_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main specular_base)
  add_dependencies(specular_tests ${name})
  set(env "SPECULAR_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output/${name}"
          "SPECULAR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(SPECULAR_TEST_ICD)
    list(APPEND env "VK_ICD_FILENAMES=${SPECULAR_TEST_ICD}")
  endif()
  list(APPEND env ${SPECULAR_SANITIZER_TEST_ENV})  # empty unless SPECULAR_SANITIZE
  # CMake 3.25's gtest_discover_tests flattens a list-valued ENVIRONMENT to its
  # first entry, so the environment is set by running each test (and its
  # discovery) through `cmake -E env` instead.
  set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR "${CMAKE_COMMAND};-E;env;${env}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 600)
endfunction()
add_subdirectory(support)

add_subdirectory(base)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(gpu)
add_subdirectory(render)
add_subdirectory(reflection)
add_subdirectory(samples)
add_subdirectory(reference)
add_subdirectory(passes)
add_subdirectory(integration)
add_subdirectory(demo)
add_subdirectory(package)  # the installed package, from outside
add_subdirectory(api)
if(SPECULAR_SANITIZE)
  add_subdirectory(sanitizers)  # the no-op dlclose of the sanitizer run, and its canaries
endif()
if(SPECULAR_FUZZ)
  add_subdirectory(fuzz)  # libFuzzer targets, run by tests/fuzz/run_fuzzers.sh
endif()
