# CPU images: EXR/PNG I/O, tone mapping, comparison metrics. No Vulkan.

add_library(specular_image
  atomic_file.cpp
  compare.cpp
  exr_header_check.cpp
  exr_io.cpp
  interrupt_cleanup.cpp
  png_io.cpp
  tonemap.cpp
)
target_link_libraries(specular_image
  PUBLIC specular_base glm::glm
  PRIVATE OpenEXR::OpenEXR PkgConfig::STB nlohmann_json::nlohmann_json)
