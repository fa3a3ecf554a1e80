add_library(specular_scene
  camera.cpp
  mesh_tools.cpp
  procedural.cpp
  scene_builder.cpp
  procedural_teapot.cpp
  builtin_scene.cpp
  scene_stats.cpp
  gltf_loader.cpp
  gltf/accessor.cpp  # gltf/: the loader's internals, namespace spec::scene::gltf
  gltf/convert.cpp
  gltf/file.cpp
  gltf/json_fields.cpp
  gltf/read_file.cpp
  gltf/tinygltf_guards.cpp
  gltf/primitive.cpp
  gltf_writer.cpp
)
# CPU scene data, procedural meshes and glTF I/O; no Vulkan. tinygltf and
# nlohmann_json (and stb, which measures images) stay private: no public header includes them.
target_link_libraries(specular_scene
  PUBLIC specular_base glm::glm
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json PkgConfig::STB)
