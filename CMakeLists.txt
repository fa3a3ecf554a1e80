cmake_minimum_required(VERSION 3.25)
project(specular LANGUAGES C CXX VERSION 0.4.0)

# Accurate specular reflections in real time (Roger, Holzschuch, Sillion 2006):
# a headless Vulkan 1.3 engine, the reflection module, and an Embree reference.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SPECULAR_WERROR "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict inside std::string concatenation at -O3
  # (GCC bug 105329, fixed in 13); it names libstdc++'s code, not ours.
  add_compile_options(-Wno-restrict)
endif()
if(SPECULAR_WERROR)
  add_compile_options(-Werror)
endif()
include(cmake/SpecularSanitize.cmake)  # SPECULAR_SANITIZE, SPECULAR_FUZZ

# What to build. A host engine that only wants the reflection module turns all
# three off and needs neither Embree, OpenEXR, GTest nor Google Benchmark:
#   cmake -S . -B build -DSPECULAR_BUILD_TESTS=OFF -DSPECULAR_BUILD_REFERENCE=OFF \
#         -DSPECULAR_BUILD_SAMPLES=OFF && cmake --install build --prefix DIR
option(SPECULAR_BUILD_REFERENCE "Build the Embree CPU reference renderer (needs Embree)" ON)
option(SPECULAR_BUILD_SAMPLES
       "Build the specular tool, the benchmarks and the integration host (need the reference, OpenEXR, Google Benchmark)" ON)
option(SPECULAR_BUILD_TESTS "Build the test suite (needs the reference, the samples and GTest)" ON)
if(SPECULAR_BUILD_SAMPLES AND NOT SPECULAR_BUILD_REFERENCE)
  message(FATAL_ERROR "SPECULAR_BUILD_SAMPLES=ON needs SPECULAR_BUILD_REFERENCE=ON "
                      "(the specular tool renders the Embree reference)")
endif()
if(SPECULAR_BUILD_TESTS AND NOT (SPECULAR_BUILD_SAMPLES AND SPECULAR_BUILD_REFERENCE))
  message(FATAL_ERROR "SPECULAR_BUILD_TESTS=ON needs SPECULAR_BUILD_SAMPLES=ON and "
                      "SPECULAR_BUILD_REFERENCE=ON (the tests compare with the reference and run the tool)")
endif()
# engine/image and engine/render serve the tool and the tests, not the module.
set(SPECULAR_BUILD_ENGINE_HOSTS OFF)
if(SPECULAR_BUILD_SAMPLES OR SPECULAR_BUILD_TESTS)
  set(SPECULAR_BUILD_ENGINE_HOSTS ON)
endif()

# Every dependency comes from Debian's packages; see third_party_notes/.
find_package(Vulkan 1.3 REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
if(SPECULAR_BUILD_REFERENCE)
  find_package(embree 3 CONFIG REQUIRED)
endif()
if(SPECULAR_BUILD_ENGINE_HOSTS)
  find_package(OpenEXR CONFIG REQUIRED)
  find_package(benchmark CONFIG REQUIRED)
endif()
if(SPECULAR_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
endif()

include(cmake/SpecularShaders.cmake)
enable_testing()

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(reflection)

# The installable package: libspecular_reflections.so from reflection/api's
# library, include/specular/ and SpecularReflectionsConfig.cmake
# (cmake/SpecularPackage.cmake says why one shared library).
include(cmake/SpecularPackage.cmake)
specular_install_module(specular_reflections)

if(SPECULAR_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(SPECULAR_BUILD_TESTS)
  add_subdirectory(tests)
endif()
