add_subdirectory(shape)      # exact reflector surfaces (Vulkan-free)
add_subdirectory(solver)     # the reflector and the per-vertex solver (CPU twin and compute pass)
add_subdirectory(passes)     # the paper's reflection passes and the host-facing API
add_subdirectory(api)        # the public host API (include/specular/)
add_subdirectory(envmap)     # the environment-map baseline
add_subdirectory(reference)  # the Embree CPU ray tracer
