# The installed package as a host project meets it: this build installed into
# a temporary prefix, tests/package/consumer (a small C host) configured
# against it with find_package, built, and run on the test driver (lavapipe).
# It reuses this build: only the install and the consumer's one file cost.
# A sanitized library needs its runtime preloaded into the consumer; the list
# travels with '|' for ';' through the script's command line.
string(REPLACE ";" "|" sanitizer_env "${SPECULAR_SANITIZER_TEST_ENV}")
add_test(NAME specular_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_BINARY_DIR}/test-output/specular_package_consumer
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DICD=${SPECULAR_TEST_ICD}
    "-DEXTRA_ENV=${sanitizer_env}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consume_installed_package.cmake)
set_tests_properties(specular_package_consumer PROPERTIES TIMEOUT 300)

# A host that builds the module alone: with the three options off, the project
# configures even where Embree, OpenEXR, GTest and Google Benchmark cannot be
# found (CMAKE_DISABLE_FIND_PACKAGE_<name> makes them so). Configure only, a few
# seconds; that the library links none of them at run time is checked on the
# installed library above.
add_test(NAME specular_library_only_configure
  COMMAND ${CMAKE_COMMAND} --fresh -S ${PROJECT_SOURCE_DIR}
    -B ${CMAKE_BINARY_DIR}/test-output/specular_library_only_configure -G ${CMAKE_GENERATOR}
    -DSPECULAR_BUILD_TESTS=OFF -DSPECULAR_BUILD_REFERENCE=OFF -DSPECULAR_BUILD_SAMPLES=OFF
    -DCMAKE_DISABLE_FIND_PACKAGE_embree=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenEXR=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON)
set_tests_properties(specular_library_only_configure PROPERTIES TIMEOUT 120)

# What ctest runs here but no specular_add_test binary links: the installed library.
add_dependencies(specular_tests specular_reflections_shared)
