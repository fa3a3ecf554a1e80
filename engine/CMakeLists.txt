# Project-root include paths: code includes "engine/scene/scene.h" and so on.
add_library(specular_base INTERFACE)
target_include_directories(specular_base INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(specular_base INTERFACE glm::glm)

add_subdirectory(scene)   # CPU scene data and glTF loading, no Vulkan
add_subdirectory(gpu)     # Vulkan plumbing
add_subdirectory(lighting)  # shadow-map frusta for the lights, CPU only
# The renderer and the image tools serve the tool and the tests (they need
# OpenEXR); a library-only build (SPECULAR_BUILD_SAMPLES/TESTS off) skips them.
if(SPECULAR_BUILD_ENGINE_HOSTS)
  add_subdirectory(image)   # EXR/PNG I/O, tone mapping, image metrics
  add_subdirectory(render)  # the forward renderer with shadow maps
endif()
