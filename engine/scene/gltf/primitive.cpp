#include "engine/scene/gltf/primitive.h"

#include <cmath>

#include "engine/base/error.h"
#include "engine/scene/mesh_tools.h"

namespace spec::scene::gltf {

namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

std::string text(glm::vec3 v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

int attribute(const tinygltf::Primitive& primitive, const std::string& name) {
  auto it = primitive.attributes.find(name);
  return it == primitive.attributes.end() ? -1 : it->second;
}

// glTF's rules for strips and fans, as triangle lists with the same winding.
std::vector<uint32_t> toTriangleList(int mode, const std::vector<uint32_t>& in, const std::string& path,
                                     const std::string& where) {
  const char* name = mode == TINYGLTF_MODE_TRIANGLES ? "TRIANGLES"
                     : mode == TINYGLTF_MODE_TRIANGLE_STRIP ? "TRIANGLE_STRIP" : "TRIANGLE_FAN";
  if (mode == TINYGLTF_MODE_TRIANGLES && in.size() % 3 != 0)
    fail(path, where + ": " + name + " with " + std::to_string(in.size()) +
                   " indices, not a multiple of 3");
  if (in.size() < 3)
    fail(path, where + ": " + name + " with " + std::to_string(in.size()) + " indices, fewer than 3");
  if (mode == TINYGLTF_MODE_TRIANGLES) return in;
  std::vector<uint32_t> out;
  out.reserve(3 * (in.size() - 2));
  for (size_t i = 0; i + 2 < in.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      const size_t odd = i % 2;
      out.insert(out.end(), {in[i], in[i + 1 + odd], in[i + 2 - odd]});
    } else {
      out.insert(out.end(), {in[i + 1], in[i + 2], in[0]});
    }
  }
  return out;
}

}  // namespace

Mesh convertPrimitive(const tinygltf::Primitive& primitive, AccessorReader& reader,
                      const std::string& path, const std::string& where) {
  static const char* kUnsupported[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
  if (primitive.mode >= TINYGLTF_MODE_POINTS && primitive.mode <= TINYGLTF_MODE_LINE_STRIP)
    fail(path, where + ": unsupported primitive mode " + kUnsupported[primitive.mode] +
                   " (only triangles, triangle strips and fans)");
  if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      primitive.mode != TINYGLTF_MODE_TRIANGLE_FAN)
    fail(path, where + ": unknown primitive mode " + std::to_string(primitive.mode));

  const int positionAccessor = attribute(primitive, "POSITION");
  if (positionAccessor < 0) fail(path, where + ": no POSITION attribute");
  const std::vector<glm::vec3> positions = reader.readVec3(positionAccessor, "POSITION");
  if (positions.empty()) fail(path, where + ": POSITION accessor has no vertices");
  for (size_t i = 0; i < positions.size(); ++i)
    if (!finite(positions[i]))
      fail(path, where + ": POSITION of vertex " + std::to_string(i) + " is not finite " + text(positions[i]));

  Mesh mesh;
  mesh.vertices.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) mesh.vertices[i].position = positions[i];

  std::vector<uint32_t> indices;
  if (primitive.indices >= 0) {
    indices = reader.readIndices(primitive.indices);
    for (size_t i = 0; i < indices.size(); ++i)
      if (indices[i] >= positions.size())
        fail(path, where + ": index " + std::to_string(indices[i]) + " at position " + std::to_string(i) +
                       " is out of range (" + std::to_string(positions.size()) + " vertices)");
  } else {
    indices.resize(positions.size());
    for (size_t i = 0; i < indices.size(); ++i) indices[i] = uint32_t(i);
  }
  // Strips stitch with repeated indices; a triangle with two equal corners has no area.
  const std::vector<uint32_t> list = toTriangleList(primitive.mode, indices, path, where);
  for (size_t t = 0; t < list.size(); t += 3) {
    const uint32_t a = list[t], b = list[t + 1], c = list[t + 2];
    if (a != b && b != c && a != c) mesh.indices.insert(mesh.indices.end(), {a, b, c});
  }

  bool needNormals = true;
  if (const int normalAccessor = attribute(primitive, "NORMAL"); normalAccessor >= 0) {
    const std::vector<glm::vec3> normals = reader.readVec3(normalAccessor, "NORMAL");
    if (normals.size() != positions.size())
      fail(path, where + ": NORMAL has " + std::to_string(normals.size()) + " elements but POSITION has " +
                     std::to_string(positions.size()));
    needNormals = false;
    for (size_t i = 0; i < normals.size(); ++i) {
      if (!finite(normals[i]))
        fail(path, where + ": NORMAL of vertex " + std::to_string(i) + " is not finite " + text(normals[i]));
      const float length = glm::length(normals[i]);
      if (length > 0.0f) {
        mesh.vertices[i].normal = normals[i] / length;
      } else {
        needNormals = true;  // a zero normal carries no direction: compute them all
      }
    }
  }
  if (needNormals) computeVertexNormals(mesh);

  if (const int uvAccessor = attribute(primitive, "TEXCOORD_0"); uvAccessor >= 0) {
    const std::vector<glm::vec2> uvs = reader.readTexcoord(uvAccessor, "TEXCOORD_0");
    if (uvs.size() != positions.size())
      fail(path, where + ": TEXCOORD_0 has " + std::to_string(uvs.size()) + " elements but POSITION has " +
                     std::to_string(positions.size()));
    for (size_t i = 0; i < uvs.size(); ++i) {
      if (!finite(uvs[i])) fail(path, where + ": TEXCOORD_0 of vertex " + std::to_string(i) + " is not finite");
      mesh.vertices[i].uv = uvs[i];
    }
  }
  return mesh;
}

}  // namespace spec::scene::gltf
