# The integration host (samples/integration) drawing its moving scene with two
# frames in flight, each kept frame against the Embree reference of the same
# frame, with validation (synchronization included) and leak checks on.
specular_add_test(specular_integration_tests
  SOURCES moving_host_test.cpp
  LIBS specular_integration_host specular_reference specular_image specular_test_support
)

# The example's command line: a bad value is one line naming the option, exit 2.
add_test(NAME specular_integration_example_rejects_bad_values
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:specular_integration_example>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bad_arguments.cmake)
add_dependencies(specular_tests specular_integration_example)
