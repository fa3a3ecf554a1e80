#include "engine/scene/gltf_writer.h"

#include <cstring>
#include <map>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "engine/base/error.h"

namespace spec::scene {

namespace {

// Appends raw data to the one buffer, as a buffer view and an accessor over it.
class BufferWriter {
 public:
  explicit BufferWriter(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  int add(const void* data, size_t bytes, size_t count, int type, int componentType, int target) {
    std::vector<unsigned char>& buffer = model_.buffers[0].data;
    while (buffer.size() % 4 != 0) buffer.push_back(0);  // keep every view 4-byte aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), begin, begin + bytes);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = int(model_.bufferViews.size() - 1);
    accessor.count = count;
    accessor.type = type;
    accessor.componentType = componentType;
    model_.accessors.push_back(accessor);
    return int(model_.accessors.size() - 1);
  }

 private:
  tinygltf::Model& model_;
};

struct MeshAccessors {
  int position, normal, uv, indices;
};

MeshAccessors writeMesh(const Mesh& mesh, BufferWriter& writer, tinygltf::Model& model) {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const Vertex& v : mesh.vertices) {
    positions.push_back(v.position);
    normals.push_back(v.normal);
    uvs.push_back(v.uv);
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  MeshAccessors a;
  a.position = writer.add(positions.data(), positions.size() * 12, positions.size(), TINYGLTF_TYPE_VEC3,
                          TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
  model.accessors[size_t(a.position)].minValues = {lo.x, lo.y, lo.z};  // glTF requires POSITION bounds
  model.accessors[size_t(a.position)].maxValues = {hi.x, hi.y, hi.z};
  a.normal = writer.add(normals.data(), normals.size() * 12, normals.size(), TINYGLTF_TYPE_VEC3,
                        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
  a.uv = writer.add(uvs.data(), uvs.size() * 8, uvs.size(), TINYGLTF_TYPE_VEC2, TINYGLTF_COMPONENT_TYPE_FLOAT,
                    TINYGLTF_TARGET_ARRAY_BUFFER);
  a.indices = writer.add(mesh.indices.data(), mesh.indices.size() * 4, mesh.indices.size(), TINYGLTF_TYPE_SCALAR,
                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  return a;
}

tinygltf::Material writeMaterial(const Material& m) {
  tinygltf::Material out;
  out.name = m.name;
  out.pbrMetallicRoughness.baseColorFactor = {m.baseColorFactor.r, m.baseColorFactor.g, m.baseColorFactor.b,
                                              m.baseColorFactor.a};
  out.pbrMetallicRoughness.metallicFactor = m.metallic;
  out.pbrMetallicRoughness.roughnessFactor = m.roughness;
  out.emissiveFactor = {m.emissive.r, m.emissive.g, m.emissive.b};
  if (m.baseColorTexture >= 0) out.pbrMetallicRoughness.baseColorTexture.index = m.baseColorTexture;
  return out;
}

tinygltf::Value reflectorExtras(const Reflector& reflector) {
  const char* shape = reflector.shape == ReflectorShape::Sphere      ? "sphere"
                      : reflector.shape == ReflectorShape::Ellipsoid ? "ellipsoid"
                                                                     : "mesh";
  tinygltf::Value::Object object{{"shape", tinygltf::Value(std::string(shape))}};
  if (reflector.center) {
    tinygltf::Value::Array center;
    for (int i = 0; i < 3; ++i) center.emplace_back(double((*reflector.center)[i]));
    object["center"] = tinygltf::Value(center);
  }
  return tinygltf::Value(tinygltf::Value::Object{{"reflector", tinygltf::Value(object)}});
}

std::vector<double> toDoubles(const glm::mat4& m) {
  const float* p = glm::value_ptr(m);
  return std::vector<double>(p, p + 16);  // both column-major
}

// A node frame at `origin` whose -Z axis is `forward`.
glm::mat4 frameLookingAlong(glm::vec3 origin, glm::vec3 forward) {
  const glm::vec3 z = -glm::normalize(forward);
  const glm::vec3 helper = std::abs(z.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 x = glm::normalize(glm::cross(helper, z));
  const glm::vec3 y = glm::cross(z, x);
  return glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), glm::vec4(origin, 1));
}

}  // namespace

void writeGltf(const Scene& scene, const std::string& path, GltfContainer container) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "specular";
  BufferWriter writer(model);

  std::vector<MeshAccessors> accessors;
  for (const Mesh& mesh : scene.meshes) accessors.push_back(writeMesh(mesh, writer, model));
  for (const Material& material : scene.materials) model.materials.push_back(writeMaterial(material));
  for (const Texture& texture : scene.textures) {
    tinygltf::Image image;
    image.name = texture.name;
    image.width = int(texture.width);
    image.height = int(texture.height);
    image.component = 4;
    image.bits = 8;
    image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image.mimeType = "image/png";
    image.image = texture.rgba8;
    model.images.push_back(image);
    tinygltf::Texture t;
    t.source = int(model.images.size() - 1);
    model.textures.push_back(t);
  }

  tinygltf::Scene root;
  // glTF puts the material on the primitive, so each (mesh, material) pair is one glTF mesh.
  std::map<std::pair<uint32_t, uint32_t>, int> gltfMeshes;
  for (const Instance& instance : scene.instances) {
    if (instance.mesh >= scene.meshes.size() || instance.material >= scene.materials.size())
      fail(path, "instance \"" + instance.name + "\" refers to a mesh or material the scene lacks");
    const auto key = std::make_pair(instance.mesh, instance.material);
    if (!gltfMeshes.count(key)) {
      tinygltf::Primitive primitive;
      const MeshAccessors& a = accessors[instance.mesh];
      primitive.attributes = {{"POSITION", a.position}, {"NORMAL", a.normal}, {"TEXCOORD_0", a.uv}};
      primitive.indices = a.indices;
      primitive.material = int(instance.material);
      primitive.mode = TINYGLTF_MODE_TRIANGLES;
      tinygltf::Mesh mesh;
      mesh.name = scene.meshes[instance.mesh].name;
      mesh.primitives.push_back(primitive);
      model.meshes.push_back(mesh);
      gltfMeshes[key] = int(model.meshes.size() - 1);
    }
    tinygltf::Node node;
    node.name = instance.name;
    node.mesh = gltfMeshes[key];
    node.matrix = toDoubles(instance.transform);
    if (instance.reflector) node.extras = reflectorExtras(*instance.reflector);
    model.nodes.push_back(node);
    root.nodes.push_back(int(model.nodes.size() - 1));
  }
  for (const Camera& camera : scene.cameras) {
    tinygltf::Camera c;
    c.name = camera.name;
    c.type = "perspective";
    c.perspective.yfov = glm::radians(double(camera.yfovDegrees));
    c.perspective.znear = camera.znear;
    c.perspective.zfar = camera.zfar;
    model.cameras.push_back(c);
    tinygltf::Node node;
    node.name = camera.name;
    node.camera = int(model.cameras.size() - 1);
    node.matrix = toDoubles(glm::inverse(glm::lookAtRH(camera.eye, camera.target, camera.up)));
    model.nodes.push_back(node);
    root.nodes.push_back(int(model.nodes.size() - 1));
  }
  for (const Light& light : scene.lights) {
    tinygltf::Light l;
    l.name = light.name;
    l.type = light.type == LightType::Point ? "point" : light.type == LightType::Spot ? "spot" : "directional";
    l.color = {light.color.r, light.color.g, light.color.b};
    l.intensity = light.intensity;
    l.range = light.range;
    l.spot.innerConeAngle = light.innerConeAngle;
    l.spot.outerConeAngle = light.outerConeAngle;
    model.lights.push_back(l);
    tinygltf::Node node;
    node.name = light.name;
    node.matrix = toDoubles(frameLookingAlong(light.position, light.direction));
    node.extensions["KHR_lights_punctual"] = tinygltf::Value(
        tinygltf::Value::Object{{"light", tinygltf::Value(int(model.lights.size() - 1))}});
    model.nodes.push_back(node);
    root.nodes.push_back(int(model.nodes.size() - 1));
  }
  model.scenes.push_back(root);
  model.defaultScene = 0;

  tinygltf::TinyGLTF gltf;
  const bool embedBuffers = container != GltfContainer::ExternalBuffer;
  const bool binary = container == GltfContainer::Binary;
  if (!gltf.WriteGltfSceneToFile(&model, path, true, embedBuffers, true, binary))
    fail(path, "could not be written");
}

}  // namespace spec::scene
