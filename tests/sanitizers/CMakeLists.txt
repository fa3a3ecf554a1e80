# Sanitizer builds only (SPECULAR_SANITIZE=ON): the no-op dlclose preloaded in
# the test run, and canaries that check the run catches what it must.

# A dlclose that does nothing, preloaded (SPECULAR_SANITIZER_TEST_ENV) only in
# the sanitizer run: the Vulkan loader unloads the validation layer and the
# driver in vkDestroyInstance, before LeakSanitizer checks at exit, and the
# stacks of what they leaked then point into unmapped memory that no
# suppression can name. Kept loaded, they are suppressed by library name
# (lsan.supp). Not instrumented: it is preloaded beside the sanitizer runtime.
add_library(specular_no_dlclose SHARED no_dlclose.c)
set_target_properties(specular_no_dlclose PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra" LINK_OPTIONS "")

# One defect per mode; each must be reported, and be fatal (no "survived").
add_executable(specular_sanitizer_canary canary.cpp)
target_link_libraries(specular_sanitizer_canary PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(specular_tests specular_no_dlclose specular_sanitizer_canary)
foreach(check
    "heap-overflow|AddressSanitizer: heap-buffer-overflow"
    "signed-overflow|runtime error: signed integer overflow"
    "float-cast|runtime error: .* is outside the range of representable values"
    "leak|LeakSanitizer: detected memory leaks"
    "dlclose|still loaded after dlclose")
  string(FIND "${check}" "|" bar)
  string(SUBSTRING "${check}" 0 ${bar} mode)
  math(EXPR start "${bar} + 1")
  string(SUBSTRING "${check}" ${start} -1 report)
  add_test(NAME sanitizer_catches_${mode}
           COMMAND ${CMAKE_COMMAND} -E env ${SPECULAR_SANITIZER_TEST_ENV}
                   $<TARGET_FILE:specular_sanitizer_canary> ${mode})
  set_tests_properties(sanitizer_catches_${mode} PROPERTIES
                       PASS_REGULAR_EXPRESSION "${report}" FAIL_REGULAR_EXPRESSION "survived")
endforeach()
