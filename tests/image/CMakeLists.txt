
specular_add_test(specular_image_tests
  SOURCES
    atomic_file_test.cpp
    compare_test.cpp
    exr_io_test.cpp
    interrupt_cleanup_test.cpp
    png_io_test.cpp
    tonemap_test.cpp
  LIBS specular_image OpenEXR::OpenEXR nlohmann_json::nlohmann_json)
