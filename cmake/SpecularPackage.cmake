# The installable package: `cmake --install build --prefix DIR` gives a host
#   DIR/include/specular/*.h                 the public C API
#   DIR/lib/libspecular_reflections.so*      the module, one shared library
#   DIR/lib/cmake/SpecularReflections/       SpecularReflectionsConfig.cmake,
#                                            its version file and the targets
# exporting SpecularReflections::reflections.
#
# Why one shared library: the module is built from several internal static
# libraries (engine/gpu, engine/scene, reflection/...) with their own
# dependencies (glm, tinygltf, nlohmann_json). Linked into one .so that
# exports only the C API, none of that reaches the host: no internal target to
# export, no find_dependency but Vulkan's, no C++ ABI across the boundary.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Static libraries linked into a shared one need position-independent code:
# sets it on every static library `target` links, directly or not.
function(specular_position_independent_closure target)
  get_target_property(libraries ${target} LINK_LIBRARIES)
  if(NOT libraries)
    return()
  endif()
  foreach(library IN LISTS libraries)
    if(NOT TARGET ${library})
      continue()
    endif()
    get_target_property(alias ${library} ALIASED_TARGET)
    if(alias)
      set(library ${alias})
    endif()
    get_target_property(type ${library} TYPE)
    get_target_property(imported ${library} IMPORTED)
    get_target_property(done ${library} POSITION_INDEPENDENT_CODE)
    if(imported OR done)
      continue()
    endif()
    if(type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "OBJECT_LIBRARY")
      set_target_properties(${library} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    endif()
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      specular_position_independent_closure(${library})
    endif()
  endforeach()
endfunction()

# specular_install_module(<implementation>): the shared library
# libspecular_reflections.so (target specular_reflections_shared, exported as
# SpecularReflections::reflections) holding every object of the static library
# <implementation> (the C API's implementation) and what it links, its
# install rules and the package files. The repository's own hosts link
# <implementation> itself; the integration host and the package test link the
# shared library, exactly as installed.
function(specular_install_module implementation)
  # The header's SPECULAR_HEADER_VERSION and the project's version are one.
  file(STRINGS ${PROJECT_SOURCE_DIR}/include/specular/reflections.h version_line
       REGEX "^#define SPECULAR_HEADER_VERSION ")
  string(REGEX MATCH "\\(([0-9]+), ([0-9]+), ([0-9]+)\\)" _ "${version_line}")
  if(NOT "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}.${CMAKE_MATCH_3}" STREQUAL PROJECT_VERSION)
    message(FATAL_ERROR "include/specular/reflections.h: SPECULAR_HEADER_VERSION "
                        "(${CMAKE_MATCH_1}.${CMAKE_MATCH_2}.${CMAKE_MATCH_3}) differs from the "
                        "project's version ${PROJECT_VERSION}")
  endif()

  set_target_properties(${implementation} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  specular_position_independent_closure(${implementation})
  # The header is its only source: every object comes from <implementation>.
  add_library(specular_reflections_shared SHARED
              ${PROJECT_SOURCE_DIR}/include/specular/reflections.h)
  add_library(SpecularReflections::reflections ALIAS specular_reflections_shared)
  set_target_properties(specular_reflections_shared PROPERTIES
    OUTPUT_NAME specular_reflections
    LINKER_LANGUAGE CXX
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}  # the header: structs stay compatible within a major version
    EXPORT_NAME reflections
    LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/specular_reflections.map)
  target_link_libraries(specular_reflections_shared
    PUBLIC Vulkan::Headers
    PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${implementation}>")
  target_link_options(specular_reflections_shared PRIVATE
    "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/specular_reflections.map"
    "LINKER:--no-undefined"
    # Only what the library's code calls becomes a run-time dependency: the
    # scene library's glTF loader (and its tinygltf) is linked in but unused.
    "LINKER:--as-needed")
  target_include_directories(specular_reflections_shared PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

  install(TARGETS specular_reflections_shared EXPORT SpecularReflectionsTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/specular
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/SpecularReflections)
  install(EXPORT SpecularReflectionsTargets NAMESPACE SpecularReflections::
          DESTINATION ${package_dir})
  configure_package_config_file(
    ${PROJECT_SOURCE_DIR}/cmake/SpecularReflectionsConfig.cmake.in
    ${PROJECT_BINARY_DIR}/package/SpecularReflectionsConfig.cmake
    INSTALL_DESTINATION ${package_dir})
  # Structs are versioned within a major version (the header's rule).
  write_basic_package_version_file(
    ${PROJECT_BINARY_DIR}/package/SpecularReflectionsConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/package/SpecularReflectionsConfig.cmake
                ${PROJECT_BINARY_DIR}/package/SpecularReflectionsConfigVersion.cmake
          DESTINATION ${package_dir})
endfunction()
