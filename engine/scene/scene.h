#pragma once
// Plain CPU description of a scene: meshes, materials, lights, cameras and the
// instances that place meshes in the world. No Vulkan here, so the Embree
// reference, the solver's CPU twin and the tests use it without a device.
//
// Conventions (shared by the rasterizer and the reference renderer):
// - World space is right-handed, +Y up, lengths in metres (glTF's).
// - Every glTF primitive becomes one Mesh with one material; an Instance places
//   a Mesh with a node's world transform.
// - Lights follow KHR_lights_punctual units: point and spot intensity in
//   candela (W/sr here, since we render radiometric linear values), directional
//   in lux (W/m^2). Colours are linear RGB.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace spec::scene {

struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
};

struct Mesh {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise front faces
};

// An 8-bit RGBA image as stored in the file (base colour textures are sRGB).
struct Texture {
  std::string name;
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba8;
};

// glTF's metallic-roughness material, the factors and the base colour texture.
struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  int32_t baseColorTexture = -1;  // index into Scene::textures, -1 for none
  float metallic = 1.0f;
  float roughness = 1.0f;
  glm::vec3 emissive{0.0f};
};

// How a reflector's exact surface is described (node extras "reflector").
enum class ReflectorShape { Mesh, Sphere, Ellipsoid };

struct Reflector {
  ReflectorShape shape = ReflectorShape::Mesh;
  // The centre O of the star-shaped parameterisation, world space; when absent
  // it is the centre of the instance's world-space bounds.
  std::optional<glm::vec3> center;
};

struct Instance {
  std::string name;
  uint32_t mesh = 0;
  uint32_t material = 0;
  glm::mat4 transform{1.0f};  // object to world
  std::optional<Reflector> reflector;
};

enum class LightType { Point, Directional, Spot };

struct Light {
  std::string name;
  LightType type = LightType::Point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  glm::vec3 position{0.0f};              // point, spot
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // directional, spot: where light travels
  float range = 0.0f;                    // 0: infinite
  float innerConeAngle = 0.0f;           // spot, radians
  float outerConeAngle = 0.7853982f;     // spot, radians
};

struct Camera {
  std::string name;
  glm::vec3 eye{0.0f, 0.0f, 5.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float yfovDegrees = 45.0f;
  float znear = 0.05f;
  float zfar = 100.0f;
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Instance> instances;
  std::vector<Light> lights;
  std::vector<Camera> cameras;
};

}  // namespace spec::scene
