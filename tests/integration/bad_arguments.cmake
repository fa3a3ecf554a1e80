# cmake -DPROGRAM=specular_integration_example -P bad_arguments.cmake
# Each bad command line must exit 2 with an error naming the option on its
# first line, before any Vulkan work.
foreach(case "--size;0x64;--size" "--size;64;--size" "--frames;-3;--frames"
             "--frames-in-flight;9;--frames-in-flight" "--keep;1,x;--keep" "--color;red;--color"
             "--out-dir;--out-dir")
  list(POP_BACK case expected)
  execute_process(COMMAND ${PROGRAM} ${case} RESULT_VARIABLE result OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  string(REGEX MATCH "^[^\n]*" first "${err}")
  if(NOT result EQUAL 2 OR NOT first MATCHES "^${expected}: ")
    message(FATAL_ERROR "'${case}': exit ${result}, first line '${first}' (want 2 and '${expected}: ...')")
  endif()
endforeach()
