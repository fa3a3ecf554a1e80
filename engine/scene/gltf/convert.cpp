#include "engine/scene/gltf/convert.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/base/error.h"
#include "engine/scene/gltf/limits.h"

namespace spec::scene::gltf {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Finite once converted to float: casting a larger double to float is undefined.
bool fitsFloat(double value) { return std::isfinite(value) && std::fabs(value) <= std::numeric_limits<float>::max(); }

bool fitFloat(const std::vector<double>& values) {
  for (double v : values)
    if (!fitsFloat(v)) return false;
  return true;
}

// A property that must be absent or hold exactly `size` finite numbers.
void requireSize(const std::vector<double>& values, size_t size, const char* property, const std::string& path,
                 const std::string& where) {
  if (values.empty()) return;
  if (values.size() != size)
    fail(path, where + ": " + property + " has " + std::to_string(values.size()) + " values, expected " +
                   std::to_string(size));
  if (!fitFloat(values)) fail(path, where + ": " + property + " is not finite as a 32-bit float");
}

void requireUnitRange(double value, const char* property, const std::string& path, const std::string& where) {
  if (!(value >= 0.0 && value <= 1.0))
    fail(path, where + ": " + property + " " + std::to_string(value) + " is outside [0, 1]");
}

}  // namespace

std::string describe(const char* kind, size_t index, const std::string& name) {
  std::string text = std::string(kind) + " " + std::to_string(index);
  if (!name.empty()) text += " \"" + clipped(name) + "\"";
  return text;
}

glm::mat4 localTransform(const tinygltf::Node& node, const std::string& path, const std::string& where) {
  if (!node.matrix.empty()) {
    requireSize(node.matrix, 16, "matrix", path, where);
    glm::dmat4 m;
    std::memcpy(glm::value_ptr(m), node.matrix.data(), sizeof(double) * 16);  // both column-major
    return glm::mat4(m);
  }
  requireSize(node.translation, 3, "translation", path, where);
  requireSize(node.rotation, 4, "rotation", path, where);
  requireSize(node.scale, 3, "scale", path, where);
  glm::dvec3 t(0.0), s(1.0);
  glm::dquat r(1.0, 0.0, 0.0, 0.0);
  if (!node.translation.empty()) t = {node.translation[0], node.translation[1], node.translation[2]};
  if (!node.scale.empty()) s = {node.scale[0], node.scale[1], node.scale[2]};
  if (!node.rotation.empty()) {
    r = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // glTF: x, y, z, w
    if (!(glm::length(r) > 1e-6)) fail(path, where + ": rotation is a zero quaternion");
    r = glm::normalize(r);
  }
  const glm::dmat4 m = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
  return glm::mat4(m);
}

int32_t TextureTable::textureIndex(const tinygltf::Model& model, int texture, Scene& scene,
                                   const std::string& path) {
  if (texture < 0 || size_t(texture) >= model.textures.size())
    fail(path, "texture " + std::to_string(texture) + " is out of range (the file has " +
                   std::to_string(model.textures.size()) + " textures)");
  const int source = model.textures[size_t(texture)].source;
  const std::string where = describe("texture", size_t(texture), model.textures[size_t(texture)].name);
  if (source < 0 || size_t(source) >= model.images.size())
    fail(path, where + ": image " + std::to_string(source) + " is out of range (the file has " +
                   std::to_string(model.images.size()) + " images)");
  if (auto it = sceneIndexOfImage_.find(source); it != sceneIndexOfImage_.end()) return it->second;

  const tinygltf::Image& image = model.images[size_t(source)];
  const std::string imageName = describe("image", size_t(source), image.name);
  const size_t bytesPerChannel = image.bits == 16 ? 2 : 1;
  const size_t channels = size_t(image.component);
  if (image.width <= 0 || image.height <= 0 || channels < 1 || channels > 4 ||
      (image.bits != 8 && image.bits != 16) ||
      image.image.size() != size_t(image.width) * size_t(image.height) * channels * bytesPerChannel)
    fail(path, imageName + ": could not be decoded into pixels");
  Texture out;
  out.name = image.name.empty() ? image.uri : image.name;
  out.width = uint32_t(image.width);
  out.height = uint32_t(image.height);
  out.rgba8.resize(size_t(out.width) * out.height * 4);
  const size_t pixels = size_t(out.width) * out.height;
  for (size_t p = 0; p < pixels; ++p) {
    uint8_t value[4] = {0, 0, 0, 255};
    for (size_t c = 0; c < channels; ++c) {
      const uint8_t* at = image.image.data() + (p * channels + c) * bytesPerChannel;
      uint16_t v16 = 0;
      if (bytesPerChannel == 2) std::memcpy(&v16, at, 2);
      value[c] = bytesPerChannel == 2 ? uint8_t((v16 + 128) / 257) : at[0];
    }
    if (channels <= 2) {  // grey or grey + alpha
      value[3] = channels == 2 ? value[1] : 255;
      value[1] = value[2] = value[0];
    }
    std::memcpy(&out.rgba8[p * 4], value, 4);
  }
  scene.textures.push_back(std::move(out));
  const int32_t index = int32_t(scene.textures.size() - 1);
  sceneIndexOfImage_[source] = index;
  return index;
}

Material defaultMaterial() {
  Material material;
  material.name = "default";
  return material;  // Material's defaults are glTF's
}

bool isPerfectMirror(const Material& material) { return material.metallic == 1.0f && material.roughness == 0.0f; }

Material convertMaterial(const tinygltf::Model& model, size_t index, Scene& scene, TextureTable& textures,
                         const std::string& path) {
  const tinygltf::Material& m = model.materials[index];
  const std::string where = describe("material", index, m.name);
  const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
  Material out;
  out.name = m.name;
  requireSize(pbr.baseColorFactor, 4, "baseColorFactor", path, where);
  for (size_t c = 0; c < pbr.baseColorFactor.size(); ++c) {
    requireUnitRange(pbr.baseColorFactor[c], "baseColorFactor component", path, where);
    out.baseColorFactor[int(c)] = float(pbr.baseColorFactor[c]);
  }
  requireUnitRange(pbr.metallicFactor, "metallicFactor", path, where);
  requireUnitRange(pbr.roughnessFactor, "roughnessFactor", path, where);
  out.metallic = float(pbr.metallicFactor);
  out.roughness = float(pbr.roughnessFactor);
  requireSize(m.emissiveFactor, 3, "emissiveFactor", path, where);
  for (size_t c = 0; c < m.emissiveFactor.size(); ++c) {
    if (m.emissiveFactor[c] < 0.0) fail(path, where + ": emissiveFactor is negative");
    out.emissive[int(c)] = float(m.emissiveFactor[c]);
  }
  if (pbr.baseColorTexture.index >= 0) {
    if (pbr.baseColorTexture.texCoord != 0)
      fail(path, where + ": baseColorTexture uses TEXCOORD_" + std::to_string(pbr.baseColorTexture.texCoord) +
                     "; only TEXCOORD_0 is supported");
    out.baseColorTexture = textures.textureIndex(model, pbr.baseColorTexture.index, scene, path);
  }
  return out;
}

std::optional<Camera> convertCamera(const tinygltf::Model& model, int camera, const glm::mat4& world,
                                    const std::string& path, const std::string& where) {
  if (camera < 0 || size_t(camera) >= model.cameras.size())
    fail(path, where + ": camera " + std::to_string(camera) + " is out of range (the file has " +
                   std::to_string(model.cameras.size()) + " cameras)");
  const tinygltf::Camera& c = model.cameras[size_t(camera)];
  if (c.type != "perspective") return std::nullopt;
  const std::string cameraName = describe("camera", size_t(camera), c.name);
  const tinygltf::PerspectiveCamera& p = c.perspective;
  if (!(p.yfov > 0.0 && p.yfov < kPi))
    fail(path, cameraName + ": yfov " + std::to_string(p.yfov) + " is not in (0, pi) radians");
  if (!(p.znear > 0.0) || !fitsFloat(p.znear))
    fail(path, cameraName + ": znear " + std::to_string(p.znear) + " is not a positive 32-bit float");
  if (!(p.zfar == 0.0 || p.zfar > p.znear) || !fitsFloat(p.zfar))
    fail(path, cameraName + ": zfar " + std::to_string(p.zfar) + " is not a 32-bit float beyond znear");
  Camera out;
  out.name = c.name;
  out.yfovDegrees = float(p.yfov * 180.0 / kPi);
  out.znear = float(p.znear);
  // An infinite far plane (zfar absent) becomes a far one: our projection is finite.
  out.zfar = p.zfar > 0.0 ? float(p.zfar) : std::max(1.0e4f, out.znear * 1.0e5f);
  if (!std::isfinite(out.zfar)) fail(path, cameraName + ": znear " + std::to_string(p.znear) + " is too large");
  const glm::vec3 eye(world[3]);
  const glm::vec3 forward(world * glm::vec4(0, 0, -1, 0));
  const glm::vec3 up(world * glm::vec4(0, 1, 0, 0));
  if (!(glm::length(forward) > 1e-12f) || !(glm::length(glm::cross(forward, up)) > 1e-12f))
    fail(path, where + ": the camera's transform is singular");
  out.eye = eye;
  out.target = eye + glm::normalize(forward);
  out.up = glm::normalize(up);
  return out;
}

int nodeLight(const tinygltf::Node& node, const std::string& path, const std::string& where) {
  auto it = node.extensions.find("KHR_lights_punctual");
  if (it == node.extensions.end()) return -1;
  const tinygltf::Value& ext = it->second;
  if (!ext.IsObject() || !ext.Has("light") || !ext.Get("light").IsNumber())
    fail(path, where + ": KHR_lights_punctual has no light index");
  return ext.Get("light").GetNumberAsInt();
}

Light convertLight(const tinygltf::Model& model, int light, const glm::mat4& world, const std::string& path,
                   const std::string& where) {
  if (light < 0 || size_t(light) >= model.lights.size())
    fail(path, where + ": light " + std::to_string(light) + " is out of range (the file has " +
                   std::to_string(model.lights.size()) + " lights)");
  const tinygltf::Light& l = model.lights[size_t(light)];
  const std::string lightName = describe("light", size_t(light), l.name);
  Light out;
  out.name = l.name;
  if (l.type == "point") {
    out.type = LightType::Point;
  } else if (l.type == "directional") {
    out.type = LightType::Directional;
  } else if (l.type == "spot") {
    out.type = LightType::Spot;
  } else {
    fail(path, lightName + ": type \"" + clipped(l.type) + "\" is not point, directional or spot");
  }
  requireSize(l.color, 3, "color", path, lightName);
  if (!l.color.empty()) out.color = glm::vec3(float(l.color[0]), float(l.color[1]), float(l.color[2]));
  if (!(out.color.r >= 0 && out.color.g >= 0 && out.color.b >= 0)) fail(path, lightName + ": color is negative");
  if (!(l.intensity >= 0.0) || !fitsFloat(l.intensity))
    fail(path, lightName + ": intensity " + std::to_string(l.intensity) + " is not a non-negative 32-bit float");
  if (!(l.range >= 0.0) || !fitsFloat(l.range))
    fail(path, lightName + ": range " + std::to_string(l.range) + " is not a non-negative 32-bit float");
  out.intensity = float(l.intensity);
  out.range = float(l.range);
  if (out.type == LightType::Spot) {
    const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
    if (!(inner >= 0.0 && inner < outer && outer <= kPi / 2.0))
      fail(path, lightName + ": cone angles (inner " + std::to_string(inner) + ", outer " +
                     std::to_string(outer) + ") must satisfy 0 <= inner < outer <= pi/2");
    out.innerConeAngle = float(inner);
    out.outerConeAngle = float(outer);
  }
  out.position = glm::vec3(world[3]);
  const glm::vec3 direction(world * glm::vec4(0, 0, -1, 0));
  if (!(glm::length(direction) > 1e-12f)) fail(path, where + ": the light's transform is singular");
  out.direction = glm::normalize(direction);
  return out;
}

std::optional<Reflector> reflectorFromExtras(const std::string& extrasJson, const std::string& path,
                                             const std::string& where) {
  // Raw JSON rather than tinygltf::Value, which drops empty objects ("reflector": {}).
  if (extrasJson.empty()) return std::nullopt;
  const nlohmann::json extras = nlohmann::json::parse(extrasJson, nullptr, false);
  if (!extras.is_object() || !extras.contains("reflector")) return std::nullopt;
  const nlohmann::json& r = extras["reflector"];
  if (!r.is_object()) fail(path, where + ": extras.reflector is not an object");
  Reflector out;
  if (r.contains("shape")) {
    const nlohmann::json& shape = r["shape"];
    const std::string name = shape.is_string() ? shape.get<std::string>() : std::string();
    if (name == "sphere") {
      out.shape = ReflectorShape::Sphere;
    } else if (name == "ellipsoid") {
      out.shape = ReflectorShape::Ellipsoid;
    } else if (name == "mesh") {
      out.shape = ReflectorShape::Mesh;
    } else {
      fail(path, where + ": reflector shape " + clipped(shape.is_string() ? "\"" + name + "\"" : shape.dump()) +
                     " is not \"sphere\", \"ellipsoid\" or \"mesh\"");
    }
  }
  if (r.contains("center")) {
    const nlohmann::json& c = r["center"];
    glm::vec3 center(0.0f);
    bool valid = c.is_array() && c.size() == 3;
    for (size_t i = 0; valid && i < 3; ++i) {
      valid = c[i].is_number() && fitsFloat(c[i].get<double>());
      if (valid) center[int(i)] = float(c[i].get<double>());
    }
    if (!valid) fail(path, where + ": reflector center " + clipped(c.dump()) + " is not an array of 3 finite 32-bit floats");
    out.center = center;
  }
  return out;
}

}  // namespace spec::scene::gltf
