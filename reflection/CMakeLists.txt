add_subdirectory(shape)      # exact reflector surfaces (Vulkan-free)
add_subdirectory(solver)     # the reflector and the per-vertex solver (CPU twin and compute pass)
add_subdirectory(api)        # the public host API (include/specular/)
# The passes over engine/render and the environment-map baseline serve the
# tool and the tests; a library-only build skips them with engine/render.
if(SPECULAR_BUILD_ENGINE_HOSTS)
  add_subdirectory(passes)   # the paper's reflection passes and the host-facing API
  add_subdirectory(envmap)   # the environment-map baseline
endif()
if(SPECULAR_BUILD_REFERENCE)
  add_subdirectory(reference)  # the Embree CPU ray tracer
endif()
