#include "engine/render/scene_packing.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <unordered_map>

#include "engine/base/error.h"
#include "engine/scene/light_data.h"

namespace spec::render {

namespace {

std::string named(const char* kind, size_t index, const std::string& name) {
  std::string label = std::string(kind) + " " + std::to_string(index);
  if (!name.empty()) label += " '" + name + "'";
  return label;
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }
bool finite(const glm::mat4& m) {
  return finite(m[0]) && finite(m[1]) && finite(m[2]) && finite(m[3]);
}

void checkMesh(const scene::Mesh& mesh, size_t index) {
  const std::string label = named("mesh", index, mesh.name);
  if (mesh.indices.size() % 3 != 0)
    fail(label, std::to_string(mesh.indices.size()) + " indices is not a multiple of 3");
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const scene::Vertex& vertex = mesh.vertices[v];
    if (!finite(vertex.position) || !finite(vertex.normal) || !std::isfinite(vertex.uv.x) ||
        !std::isfinite(vertex.uv.y))
      fail(label, "vertex " + std::to_string(v) + " is not finite");
  }
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.vertices.size())
      fail(label, "index " + std::to_string(i) + " = " + std::to_string(mesh.indices[i]) +
                      " out of range (" + std::to_string(mesh.vertices.size()) + " vertices)");
  }
}

gpu_shared::MaterialData packMaterial(const scene::Material& material, size_t index,
                                      size_t textureCount) {
  const std::string label = named("material", index, material.name);
  if (!finite(material.baseColorFactor) || !finite(material.emissive) ||
      !std::isfinite(material.metallic) || !std::isfinite(material.roughness))
    fail(label, "factors are not finite");
  if (material.metallic < 0.0f || material.metallic > 1.0f)
    fail(label, "metallic " + std::to_string(material.metallic) + " outside [0, 1]");
  if (material.roughness < 0.0f || material.roughness > 1.0f)
    fail(label, "roughness " + std::to_string(material.roughness) + " outside [0, 1]");
  if (material.baseColorTexture < -1 ||
      (material.baseColorTexture >= 0 && size_t(material.baseColorTexture) >= textureCount))
    fail(label, "base colour texture " + std::to_string(material.baseColorTexture) +
                    " out of range (" + std::to_string(textureCount) + " textures)");
  gpu_shared::MaterialData data{};
  data.baseColorFactor = material.baseColorFactor;
  data.emissive = glm::vec4(material.emissive, 0.0f);
  data.metallic = material.metallic;
  data.roughness = material.roughness;
  data.baseColorTexture = material.baseColorTexture;
  return data;
}

void checkLight(const scene::Light& light, size_t index) {
  const std::string label = named("light", index, light.name);
  if (!finite(light.color) || !std::isfinite(light.intensity) || !finite(light.position) ||
      !finite(light.direction) || !std::isfinite(light.range) ||
      !std::isfinite(light.innerConeAngle) || !std::isfinite(light.outerConeAngle))
    fail(label, "values are not finite");
  if (light.intensity < 0.0f) fail(label, "negative intensity");
  if (light.range < 0.0f) fail(label, "negative range");
  if (light.type != scene::LightType::Point && glm::length(light.direction) < 1.0e-6f)
    fail(label, "direction has zero length");
  if (light.type == scene::LightType::Spot &&
      !(light.innerConeAngle >= 0.0f && light.innerConeAngle < light.outerConeAngle &&
        light.outerConeAngle <= 1.5707964f))
    fail(label, "cone angles need 0 <= inner < outer <= pi/2");
}

void checkTexture(const scene::Texture& texture, size_t index) {
  const std::string label = named("texture", index, texture.name);
  if (texture.width == 0 || texture.height == 0) fail(label, "zero size");
  if (texture.rgba8.size() != size_t(texture.width) * texture.height * 4)
    fail(label, std::to_string(texture.rgba8.size()) + " bytes for " +
                    std::to_string(texture.width) + "x" + std::to_string(texture.height) +
                    " RGBA8");
}

// Welds vertices closer than `tolerance`: returns one id per vertex, equal for
// vertices at (nearly) the same position. Positions are hashed into cells of
// the tolerance's size (counted from `origin`, the mesh's lower bound) and
// compared with the 27 cells around them.
std::vector<uint32_t> weldedIds(const std::vector<scene::Vertex>& vertices, glm::vec3 origin,
                                float tolerance) {
  struct CellHash {
    size_t operator()(const glm::ivec3& c) const {
      return size_t(c.x) * 73856093u ^ size_t(c.y) * 19349663u ^ size_t(c.z) * 83492791u;
    }
  };
  std::unordered_map<glm::ivec3, std::vector<uint32_t>, CellHash> cells;
  std::vector<uint32_t> ids(vertices.size());
  std::vector<glm::vec3> representatives;
  for (size_t v = 0; v < vertices.size(); ++v) {
    const glm::vec3 p = vertices[v].position;
    const glm::ivec3 cell(glm::floor((p - origin) / tolerance));
    uint32_t found = ~0u;
    for (int dz = -1; dz <= 1 && found == ~0u; ++dz)
      for (int dy = -1; dy <= 1 && found == ~0u; ++dy)
        for (int dx = -1; dx <= 1 && found == ~0u; ++dx) {
          const auto it = cells.find(cell + glm::ivec3(dx, dy, dz));
          if (it == cells.end()) continue;
          for (uint32_t id : it->second)
            if (glm::length(representatives[id] - p) <= tolerance) {
              found = id;
              break;
            }
        }
    if (found == ~0u) {
      found = uint32_t(representatives.size());
      representatives.push_back(p);
      cells[cell].push_back(found);
    }
    ids[v] = found;
  }
  return ids;
}

}  // namespace

bool isClosedMesh(const scene::Mesh& mesh) {
  if (mesh.indices.empty()) return false;
  // Weld within a tolerance relative to the mesh's size: generated seams
  // (cos 2pi vs cos 0) differ in the last bits.
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const scene::Vertex& v : mesh.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const float tolerance = std::max(1.0e-6f * glm::length(hi - lo), 1.0e-12f);
  const std::vector<uint32_t> welded = weldedIds(mesh.vertices, lo, tolerance);

  // Each directed edge must occur once, and its reverse once. A triangle
  // with two welded corners has no area: it covers no pixel and bounds
  // nothing, so it is left out (UV spheres as most exporters write them have
  // a row of those at each pole).
  std::unordered_map<uint64_t, int> directed;
  auto key = [](uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; };
  double signedVolume = 0.0;  // six times the enclosed volume, relative to lo
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t corner[3] = {welded[mesh.indices[t]], welded[mesh.indices[t + 1]],
                                welded[mesh.indices[t + 2]]};
    if (corner[0] == corner[1] || corner[1] == corner[2] || corner[2] == corner[0]) continue;
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = corner[e], b = corner[(e + 1) % 3];
      if (++directed[key(a, b)] > 1) return false;
    }
    const glm::dvec3 p0 = glm::dvec3(mesh.vertices[mesh.indices[t]].position - lo);
    const glm::dvec3 p1 = glm::dvec3(mesh.vertices[mesh.indices[t + 1]].position - lo);
    const glm::dvec3 p2 = glm::dvec3(mesh.vertices[mesh.indices[t + 2]].position - lo);
    signedVolume += glm::dot(p0, glm::cross(p1, p2));
  }
  if (directed.empty()) return false;
  for (const auto& [edge, count] : directed) {
    if (directed.find(key(uint32_t(edge & 0xffffffffu), uint32_t(edge >> 32))) == directed.end())
      return false;
  }
  // Counter-clockwise front faces enclose a positive volume. An inside-out
  // mesh would lose its visible side to back-face culling, so it counts as open.
  return signedVolume > 0.0;
}

PackedScene packScene(const scene::Scene& scene) {
  static_assert(sizeof(gpu_shared::VertexAttributes) == 32);
  static_assert(sizeof(gpu_shared::InstanceData) == 144);
  static_assert(offsetof(gpu_shared::InstanceData, material) == 128);
  static_assert(sizeof(gpu_shared::MaterialData) == 48);
  static_assert(offsetof(gpu_shared::MaterialData, metallic) == 32);
  static_assert(sizeof(gpu_shared::LightShadow) == 32);
  static_assert(sizeof(gpu_shared::FrameData) == 96);

  PackedScene packed;
  size_t vertexTotal = 0, indexTotal = 0;
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    checkMesh(scene.meshes[m], m);
    vertexTotal += scene.meshes[m].vertices.size();
    indexTotal += scene.meshes[m].indices.size();
  }
  constexpr size_t kMax = std::numeric_limits<uint32_t>::max();
  if (vertexTotal > kMax || indexTotal > kMax)
    fail("scene", std::to_string(vertexTotal) + " vertices and " + std::to_string(indexTotal) +
                      " indices exceed 32-bit indexing");
  for (size_t t = 0; t < scene.textures.size(); ++t) checkTexture(scene.textures[t], t);
  for (size_t m = 0; m < scene.materials.size(); ++m)
    packed.materials.push_back(packMaterial(scene.materials[m], m, scene.textures.size()));
  for (size_t l = 0; l < scene.lights.size(); ++l) {
    checkLight(scene.lights[l], l);
    packed.lights.push_back(scene::toLightData(scene.lights[l]));
  }

  packed.positions.reserve(vertexTotal);
  packed.attributes.reserve(vertexTotal);
  packed.indices.reserve(indexTotal);
  for (const scene::Mesh& mesh : scene.meshes) {
    MeshRange range;
    range.firstVertex = uint32_t(packed.positions.size());
    range.vertexCount = uint32_t(mesh.vertices.size());
    range.firstIndex = uint32_t(packed.indices.size());
    range.indexCount = uint32_t(mesh.indices.size());
    range.closed = isClosedMesh(mesh);
    for (const scene::Vertex& v : mesh.vertices) {
      packed.positions.emplace_back(v.position, 1.0f);
      packed.attributes.push_back({glm::vec4(v.normal, 0.0f), v.uv, glm::vec2(0.0f)});
    }
    for (uint32_t i : mesh.indices) packed.indices.push_back(range.firstVertex + i);
    packed.meshes.push_back(range);
  }

  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const scene::Instance& instance = scene.instances[i];
    const std::string label = named("instance", i, instance.name);
    if (instance.mesh >= scene.meshes.size())
      fail(label, "mesh " + std::to_string(instance.mesh) + " out of range (" +
                      std::to_string(scene.meshes.size()) + " meshes)");
    if (instance.material >= scene.materials.size())
      fail(label, "material " + std::to_string(instance.material) + " out of range (" +
                      std::to_string(scene.materials.size()) + " materials)");
    if (!finite(instance.transform)) fail(label, "transform is not finite");
    const glm::mat3 linear(instance.transform);
    const float determinant = glm::determinant(linear);
    if (!(std::abs(determinant) > 1.0e-12f)) fail(label, "transform is singular");

    const MeshRange& range = packed.meshes[instance.mesh];
    gpu_shared::InstanceData data{};
    data.objectToWorld = instance.transform;
    data.normalToWorld = glm::mat4(glm::transpose(glm::inverse(linear)));
    data.material = instance.material;
    data.mesh = instance.mesh;
    data.firstVertex = range.firstVertex;
    data.vertexCount = range.vertexCount;
    packed.instances.push_back(data);

    WorldBounds bounds{glm::vec3(std::numeric_limits<float>::max()),
                       glm::vec3(-std::numeric_limits<float>::max())};
    for (const scene::Vertex& v : scene.meshes[instance.mesh].vertices) {
      const glm::vec3 world = glm::vec3(instance.transform * glm::vec4(v.position, 1.0f));
      bounds.lo = glm::min(bounds.lo, world);
      bounds.hi = glm::max(bounds.hi, world);
    }
    packed.instanceBounds.push_back(bounds);
    lo = glm::min(lo, bounds.lo);
    hi = glm::max(hi, bounds.hi);
  }
  if (lo.x <= hi.x) {
    packed.boundsMin = lo;
    packed.boundsMax = hi;
  }
  return packed;
}

}  // namespace spec::render
