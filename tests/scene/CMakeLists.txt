# CPU-only tests of engine/scene: procedural meshes, the built-in scene, and the
# glTF loader and writer on files built by the tests themselves.
specular_add_test(specular_scene_tests
  SOURCES
    procedural_test.cpp
    builtin_scene_test.cpp
    gltf_loader_test.cpp
    gltf_errors_test.cpp
    gltf_fields_test.cpp
    gltf_hostile_test.cpp
    gltf_values_test.cpp
    gltf_accessor_budget_test.cpp
    gltf_writer_test.cpp
  LIBS specular_scene nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF  # tinygltf: the accessor reader's own test
)
