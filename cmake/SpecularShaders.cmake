# Shaders are compiled to SPIR-V at build time and embedded as C arrays:
# each shader `name.stage` becomes the header `name_stage.spv.h` in the build
# tree, defining `const uint32_t spv_name_stage[]`. glslang writes a depfile so
# an edited include rebuilds every shader that includes it.
function(specular_add_shaders target)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/spirv)
  file(MAKE_DIRECTORY ${out_dir})
  set(headers)
  foreach(source IN LISTS ARGN)
    get_filename_component(file_name ${source} NAME)
    string(REPLACE "." "_" symbol ${file_name})
    set(header ${out_dir}/${symbol}.spv.h)
    add_custom_command(
      OUTPUT ${header}
      COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 --quiet
              -I${CMAKE_CURRENT_SOURCE_DIR}
              --vn spv_${symbol} --depfile ${header}.d
              -o ${header} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
      MAIN_DEPENDENCY ${source}
      DEPFILE ${header}.d
      COMMENT "glslang ${source}"
      VERBATIM)
    list(APPEND headers ${header})
  endforeach()
  add_custom_target(${target}_spirv DEPENDS ${headers})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_spirv)
  target_include_directories(${target} INTERFACE ${out_dir})
endfunction()
