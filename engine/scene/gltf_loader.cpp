#include "engine/scene/gltf_loader.h"

#include <map>
#include <utility>
#include <vector>

#include "engine/base/error.h"
#include "engine/scene/gltf/accessor.h"
#include "engine/scene/gltf/convert.h"
#include "engine/scene/gltf/file.h"
#include "engine/scene/gltf/primitive.h"

namespace spec::scene {

namespace {

using namespace gltf;

// Walks the node tree of one glTF scene and fills a Scene, converting each
// mesh primitive and material once however many nodes use it.
class SceneBuilder {
 public:
  SceneBuilder(const tinygltf::Model& model, const std::string& path)
      : model_(model), path_(path), reader_(model, path), visited_(model.nodes.size(), false) {}

  Scene build() {
    for (const std::string& extension : model_.extensionsRequired)
      if (extension != "KHR_lights_punctual")
        fail(path_, "requires extension " + extension + ", which is not supported");
    for (int root : rootNodes()) visit(root, glm::mat4(1.0f), "scene");
    return std::move(scene_);
  }

 private:
  std::vector<int> rootNodes() const {
    if (model_.scenes.empty()) {
      // No scenes: every node that is nobody's child is a root.
      std::vector<bool> isChild(model_.nodes.size(), false);
      for (const tinygltf::Node& node : model_.nodes)
        for (int child : node.children)
          if (child >= 0 && size_t(child) < isChild.size()) isChild[size_t(child)] = true;
      std::vector<int> roots;
      for (size_t i = 0; i < isChild.size(); ++i)
        if (!isChild[i]) roots.push_back(int(i));
      return roots;
    }
    const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
    if (size_t(scene) >= model_.scenes.size())
      fail(path_, "default scene " + std::to_string(scene) + " is out of range (the file has " +
                      std::to_string(model_.scenes.size()) + " scenes)");
    return model_.scenes[size_t(scene)].nodes;
  }

  void visit(int index, const glm::mat4& parent, const std::string& referrer) {
    if (index < 0 || size_t(index) >= model_.nodes.size())
      fail(path_, referrer + ": node " + std::to_string(index) + " is out of range (the file has " +
                      std::to_string(model_.nodes.size()) + " nodes)");
    const tinygltf::Node& node = model_.nodes[size_t(index)];
    const std::string where = describe("node", size_t(index), node.name);
    if (visited_[size_t(index)])
      fail(path_, where + ": reached twice (the node hierarchy must be a tree)");
    visited_[size_t(index)] = true;
    const glm::mat4 world = parent * localTransform(node, path_, where);

    if (node.mesh >= 0) addMeshInstances(node, world, where);
    if (node.camera >= 0) {
      if (std::optional<Camera> camera = convertCamera(model_, node.camera, world, path_, where)) {
        if (camera->name.empty()) camera->name = node.name;
        scene_.cameras.push_back(*camera);
      }
    }
    if (const int light = nodeLight(node, path_, where); light >= 0) {
      Light converted = convertLight(model_, light, world, path_, where);
      if (converted.name.empty()) converted.name = node.name;
      scene_.lights.push_back(converted);
    }
    for (int child : node.children) visit(child, world, where);
  }

  void addMeshInstances(const tinygltf::Node& node, const glm::mat4& world, const std::string& where) {
    if (size_t(node.mesh) >= model_.meshes.size())
      fail(path_, where + ": mesh " + std::to_string(node.mesh) + " is out of range (the file has " +
                      std::to_string(model_.meshes.size()) + " meshes)");
    const std::optional<Reflector> extrasReflector = reflectorFromExtras(node.extras_json_string, path_, where);
    const tinygltf::Mesh& mesh = model_.meshes[size_t(node.mesh)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      Instance instance;
      instance.name = node.name.empty() ? mesh.name : node.name;
      if (mesh.primitives.size() > 1) instance.name += "#" + std::to_string(p);
      instance.mesh = meshIndex(node.mesh, p);
      instance.material = materialIndex(mesh.primitives[p].material, where);
      instance.transform = world;
      if (extrasReflector) {
        instance.reflector = extrasReflector;
      } else if (isPerfectMirror(scene_.materials[instance.material])) {
        instance.reflector = Reflector{};  // a mesh reflector centred on its bounds
      }
      scene_.instances.push_back(std::move(instance));
    }
  }

  uint32_t meshIndex(int mesh, size_t primitive) {
    const auto key = std::make_pair(mesh, primitive);
    if (auto it = meshes_.find(key); it != meshes_.end()) return it->second;
    const tinygltf::Mesh& m = model_.meshes[size_t(mesh)];
    const std::string where = describe("mesh", size_t(mesh), m.name) + " primitive " + std::to_string(primitive);
    Mesh converted = convertPrimitive(m.primitives[primitive], reader_, path_, where);
    converted.name = m.name.empty() ? "mesh " + std::to_string(mesh) : m.name;
    if (m.primitives.size() > 1) converted.name += "#" + std::to_string(primitive);
    scene_.meshes.push_back(std::move(converted));
    return meshes_[key] = uint32_t(scene_.meshes.size() - 1);
  }

  uint32_t materialIndex(int material, const std::string& where) {
    if (auto it = materials_.find(material); it != materials_.end()) return it->second;
    if (material >= 0 && size_t(material) >= model_.materials.size())
      fail(path_, where + ": material " + std::to_string(material) + " is out of range (the file has " +
                      std::to_string(model_.materials.size()) + " materials)");
    scene_.materials.push_back(material < 0 ? defaultMaterial()
                                            : convertMaterial(model_, size_t(material), scene_, textures_, path_));
    return materials_[material] = uint32_t(scene_.materials.size() - 1);
  }

  const tinygltf::Model& model_;
  const std::string& path_;
  AccessorReader reader_;
  std::vector<bool> visited_;
  Scene scene_;
  TextureTable textures_;
  std::map<std::pair<int, size_t>, uint32_t> meshes_;
  std::map<int, uint32_t> materials_;  // -1: the default material
};

}  // namespace

Scene loadGltf(const std::string& path) {
  const tinygltf::Model model = readModel(path);
  return SceneBuilder(model, path).build();
}

}  // namespace spec::scene
