#include "engine/scene/gltf_loader.h"

#include <cmath>
#include <exception>
#include <map>
#include <new>
#include <utility>
#include <vector>

#include "engine/base/error.h"
#include "engine/scene/gltf/accessor.h"
#include "engine/scene/gltf/convert.h"
#include "engine/scene/gltf/file.h"
#include "engine/scene/gltf/limits.h"
#include "engine/scene/gltf/primitive.h"

namespace spec::scene {

namespace {

using namespace gltf;

// Walks the node tree of one glTF scene and fills a Scene, converting each
// mesh primitive and material once however many nodes use it.
class SceneBuilder {
 public:
  SceneBuilder(const tinygltf::Model& model, const std::string& path, uint64_t fileBytes)
      : model_(model),
        path_(path),
        reader_(model, path, fileBytes, decodedBudget(fileBytes)),
        visited_(model.nodes.size(), false) {}

  Scene build() {
    for (const std::string& extension : model_.extensionsRequired)
      if (extension != "KHR_lights_punctual")
        fail(path_, "requires extension " + clipped(extension) + ", which is not supported");
    for (int root : rootNodes()) visitTree(root);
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

  // Depth first with children in order, as a recursive walk would go, but on
  // an explicit stack: a chain of 20,000 nodes must not overflow the call stack.
  void visitTree(int root) {
    struct Pending {
      int node;
      int parent;  // -1: the scene
      glm::mat4 parentWorld;
    };
    std::vector<Pending> pending{{root, -1, glm::mat4(1.0f)}};
    while (!pending.empty()) {
      const Pending next = pending.back();
      pending.pop_back();
      const std::string referrer =
          next.parent < 0 ? "scene" : describe("node", size_t(next.parent), model_.nodes[size_t(next.parent)].name);
      const glm::mat4 world = visit(next.node, next.parentWorld, referrer);
      const std::vector<int>& children = model_.nodes[size_t(next.node)].children;
      for (auto child = children.rbegin(); child != children.rend(); ++child)
        pending.push_back({*child, next.node, world});
    }
  }

  // Adds one node's instances, camera and light; returns its world transform.
  glm::mat4 visit(int index, const glm::mat4& parent, const std::string& referrer) {
    if (index < 0 || size_t(index) >= model_.nodes.size())
      fail(path_, referrer + ": node " + std::to_string(index) + " is out of range (the file has " +
                      std::to_string(model_.nodes.size()) + " nodes)");
    const tinygltf::Node& node = model_.nodes[size_t(index)];
    const std::string where = describe("node", size_t(index), node.name);
    if (visited_[size_t(index)])
      fail(path_, where + ": reached twice (the node hierarchy must be a tree)");
    visited_[size_t(index)] = true;
    const glm::mat4 world = parent * localTransform(node, path_, where);
    // Each local transform is finite, but a product of large scales can overflow float.
    for (int column = 0; column < 4; ++column)
      for (int row = 0; row < 4; ++row)
        if (!std::isfinite(world[column][row])) fail(path_, where + ": world transform is not finite");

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
    return world;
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
  try {
    const LoadedModel file = readModel(path);
    return SceneBuilder(file.model, path, file.fileBytes).build();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    // The limits are meant to stop this first; should one not, the message still names the file.
    fail(path, "ran out of memory while loading");
  } catch (const std::exception& e) {
    fail(path, "failed while loading: " + clipped(e.what()));
  }
}

}  // namespace spec::scene
