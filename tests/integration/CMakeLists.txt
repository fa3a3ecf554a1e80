# The host-engine integration (samples/integration): a host's own device and
# frame must give exactly the library's one-shot frame, cleanly.
specular_add_test(specular_integration_tests
  SOURCES host_integration_test.cpp
  LIBS specular_integration_host specular_reflection_passes specular_scene specular_test_support
)
