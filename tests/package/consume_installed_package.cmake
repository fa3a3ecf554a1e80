# cmake -DBUILD_DIR=... -DWORK_DIR=... -DCONSUMER_SOURCE=... -DGENERATOR=...
#       -DC_COMPILER=... [-DICD=manifest.json] -P consume_installed_package.cmake
# Installs BUILD_DIR into WORK_DIR/prefix, checks what a host gets, then
# configures, builds and runs CONSUMER_SOURCE against it. Any failure is fatal.
foreach(variable BUILD_DIR WORK_DIR CONSUMER_SOURCE GENERATOR C_COMPILER)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "consume_installed_package.cmake: -D${variable}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
                  ERROR_VARIABLE output)
  message("-- ${step}:\n${output}")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${step} failed (${result})")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# What a host gets: the header, the library and the package files; no
# programs, no internal libraries.
file(GLOB_RECURSE installed RELATIVE ${prefix} ${prefix}/*)
message("-- installed: ${installed}")
foreach(pattern "^include/specular/reflections\\.h$"
                "^lib[^/]*/libspecular_reflections\\.so\\.[0-9]"
                "/cmake/SpecularReflections/SpecularReflectionsConfig\\.cmake$"
                "/cmake/SpecularReflections/SpecularReflectionsConfigVersion\\.cmake$"
                "/cmake/SpecularReflections/SpecularReflectionsTargets\\.cmake$")
  set(found ${installed})
  list(FILTER found INCLUDE REGEX "${pattern}")
  if(NOT found)
    message(FATAL_ERROR "the install lacks a file matching ${pattern}")
  endif()
endforeach()
foreach(file IN LISTS installed)
  if(NOT file MATCHES "^include/specular/|/libspecular_reflections\\.so|/cmake/SpecularReflections/")
    message(FATAL_ERROR "the install holds ${file}, which is not part of the package")
  endif()
endforeach()

# The library needs nothing of the reference or the tools at run time.
file(GLOB library ${prefix}/lib*/libspecular_reflections.so.*.*.*)
run("readelf" readelf -d --wide ${library})
string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*" needed "${output}")
message("-- the library needs: ${needed}")
if(needed MATCHES "embree|OpenEXR|Imath|Iex|gtest|benchmark|tinygltf")
  message(FATAL_ERROR "the installed library links a dependency a host should not need: ${needed}")
endif()
# Every Vulkan function comes through the host's vkGetInstanceProcAddr: no
# libvulkan, and none of the loader's (volk's) symbols exported, only the C API.
if(needed MATCHES "vulkan")
  message(FATAL_ERROR "the installed library links the Vulkan loader: ${needed}")
endif()
run("nm" nm -D --defined-only ${library})
string(REGEX MATCHALL "[0-9a-f]+ [A-Za-z] [^\n]+" exported "${output}")
foreach(symbol IN LISTS exported)
  if(NOT symbol MATCHES " specular[A-Za-z]+$")
    message(FATAL_ERROR "the installed library exports ${symbol}, which is not the C API")
  endif()
endforeach()

run("configure the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${WORK_DIR}/consumer
    -G ${GENERATOR} -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix})
run("build the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
string(REPLACE "|" ";" environment "${EXTRA_ENV}")
if(ICD)
  list(APPEND environment VK_ICD_FILENAMES=${ICD})
endif()
run("run the consumer" ${CMAKE_COMMAND} -E env ${environment} ${WORK_DIR}/consumer/specular_consumer)
if(NOT output MATCHES "consumer: ok")
  message(FATAL_ERROR "the consumer did not report success")
endif()
