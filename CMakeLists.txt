cmake_minimum_required(VERSION 3.25)
project(specular LANGUAGES C CXX VERSION 0.1.0)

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

# Every dependency comes from Debian's packages; see third_party_notes/.
find_package(Vulkan 1.3 REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

include(cmake/SpecularShaders.cmake)
enable_testing()

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(reflection)
add_subdirectory(samples)
add_subdirectory(tests)
