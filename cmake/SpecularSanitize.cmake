# Sanitizer and fuzzing builds, switched on per build directory.
#
#   -DSPECULAR_SANITIZE=ON  every target built with AddressSanitizer (LeakSanitizer
#                           included) and UndefinedBehaviorSanitizer; any report
#                           fails the test (-fno-sanitize-recover). Tests run with
#                           the environment in SPECULAR_SANITIZER_TEST_ENV.
#   -DSPECULAR_FUZZ=ON      (clang only) the same, plus libFuzzer coverage
#                           instrumentation, and tests/fuzz/ builds the fuzz targets.
option(SPECULAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPECULAR_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies SPECULAR_SANITIZE)" OFF)

if(SPECULAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPECULAR_FUZZ needs clang with libFuzzer (Debian: clang, libclang-rt-14-dev): "
                        "configure with -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(SPECULAR_SANITIZE ON CACHE BOOL "Build with AddressSanitizer and UndefinedBehaviorSanitizer" FORCE)
endif()

set(SPECULAR_SANITIZER_TEST_ENV "")
if(NOT SPECULAR_SANITIZE)
  return()
endif()

# float-cast-overflow is part of clang's `undefined` group but not of GCC's:
# name it, so both compilers catch a NaN or out-of-range float converted to an
# integer (a pixel index, an iteration count).
set(SPECULAR_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                             -fno-omit-frame-pointer)
if(SPECULAR_FUZZ)
  # Coverage feedback for libFuzzer in every library; only the fuzz targets
  # link libFuzzer's main (-fsanitize=fuzzer, in tests/fuzz/).
  list(APPEND SPECULAR_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
endif()
add_compile_options(${SPECULAR_SANITIZER_FLAGS})
add_link_options(${SPECULAR_SANITIZER_FLAGS})

# What each test runs with: the no-op dlclose (built in tests/sanitizers/, see
# there why) preloaded, the options, and the leak suppressions. GCC links the ASan runtime as a shared library, which must come first in the
# list of loaded objects: preload it ahead of the no-op dlclose. (Clang links it
# statically into each executable, already first.)
set(preload "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND preload "${asan_runtime}")
endif()
list(APPEND preload "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/libspecular_no_dlclose.so")
list(JOIN preload ":" preload)

set(supp "${PROJECT_SOURCE_DIR}/tests/sanitizers")
set(SPECULAR_SANITIZER_TEST_ENV
    "LD_PRELOAD=${preload}"
    "ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:halt_on_error=1"
    "LSAN_OPTIONS=suppressions=${supp}/lsan.supp:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
