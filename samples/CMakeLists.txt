add_subdirectory(host)       # engine/render as a host of the public API
add_subdirectory(demo)       # the sample game scene, animated (specular demo)
add_subdirectory(specular)   # the command-line tool build/bin/specular
add_subdirectory(bench)      # build/bin/specular_bench: the solver benchmark
add_subdirectory(integration)  # build/bin/specular_integration_example: a host engine with its own device
