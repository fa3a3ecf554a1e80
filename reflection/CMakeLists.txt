add_subdirectory(shape)      # exact reflector surfaces (Vulkan-free)
add_subdirectory(solver)     # the reflector and the per-vertex solver (CPU twin and compute pass)
add_subdirectory(api)        # the public host API (include/specular/)
if(SPECULAR_BUILD_REFERENCE)
  add_subdirectory(reference)  # the Embree CPU ray tracer
endif()
