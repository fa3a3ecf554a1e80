#include "engine/scene/gltf/accessor.h"

#include <cstring>

#include "engine/base/error.h"

namespace spec::scene::gltf {

namespace {

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
  }
}

const char* componentName(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "DOUBLE";
    default: return "an unknown component type";
  }
}

template <typename T>
T load(const uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof(T));  // glTF does not promise alignment
  return value;
}

}  // namespace

void AccessorReader::fail(int accessor, const std::string& semantic, const std::string& problem) const {
  spec::fail(path_, semantic + " accessor " + std::to_string(accessor) + ": " + problem);
}

const tinygltf::Accessor& AccessorReader::accessorAt(int accessor, const std::string& semantic) const {
  if (accessor < 0 || size_t(accessor) >= model_.accessors.size())
    spec::fail(path_, semantic + " accessor " + std::to_string(accessor) + " is out of range (the file has " +
                          std::to_string(model_.accessors.size()) + " accessors)");
  const tinygltf::Accessor& a = model_.accessors[size_t(accessor)];
  if (a.sparse.isSparse) fail(accessor, semantic, "sparse accessors are not supported");
  return a;
}

AccessorReader::Elements AccessorReader::locate(int index, const tinygltf::Accessor& accessor,
                                                const std::string& semantic, size_t elementSize,
                                                size_t decodedSize) {
  Elements elements;
  elements.count = accessor.count;
  elements.componentType = accessor.componentType;
  elements.stride = elementSize;
  // count is at most kMaxFileBytes (checked in the JSON) and sizes are small: no overflow.
  const uint64_t bytes = uint64_t(accessor.count) * decodedSize;
  const std::string size = std::to_string(accessor.count) + " elements of " + std::to_string(decodedSize) +
                           " bytes (" + std::to_string(bytes) + " bytes)";
  if (accessor.bufferView < 0 && bytes > fileBytes_)
    fail(index, semantic, size + " without a bufferView would expand past the file's own " +
                              std::to_string(fileBytes_) + " bytes");
  if (bytes > decodedBudget_ - decodedBytes_)
    fail(index, semantic, size + " would take the scene past the loader's limit of " +
                              std::to_string(decodedBudget_) + " bytes of accessor data (" +
                              std::to_string(decodedBytes_) + " read before)");
  decodedBytes_ += bytes;
  if (accessor.bufferView < 0) return elements;  // glTF: no buffer view means zeros
  if (size_t(accessor.bufferView) >= model_.bufferViews.size())
    fail(index, semantic, "bufferView " + std::to_string(accessor.bufferView) +
                              " is out of range (the file has " +
                              std::to_string(model_.bufferViews.size()) + " buffer views)");
  const tinygltf::BufferView& view = model_.bufferViews[size_t(accessor.bufferView)];
  const std::string viewName = "bufferView " + std::to_string(accessor.bufferView);
  if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
    fail(index, semantic, viewName + " refers to buffer " + std::to_string(view.buffer) +
                              ", out of range (the file has " + std::to_string(model_.buffers.size()) +
                              " buffers)");
  const std::vector<unsigned char>& buffer = model_.buffers[size_t(view.buffer)].data;
  if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
    fail(index, semantic, viewName + " (bytes " + std::to_string(view.byteOffset) + " to " +
                              std::to_string(view.byteOffset + view.byteLength) + ") lies outside buffer " +
                              std::to_string(view.buffer) + " (" + std::to_string(buffer.size()) +
                              " bytes)");
  if (view.byteStride != 0) {
    if (view.byteStride < elementSize)
      fail(index, semantic, viewName + " byteStride " + std::to_string(view.byteStride) +
                                " is smaller than the element size " + std::to_string(elementSize));
    elements.stride = view.byteStride;
  }
  // The last element must end inside the view: offset + (count - 1) * stride + size <= length,
  // evaluated without overflow.
  if (accessor.count > 0) {
    const size_t length = view.byteLength;
    const bool fits = accessor.byteOffset <= length && elementSize <= length - accessor.byteOffset &&
                      (accessor.count - 1) <= (length - accessor.byteOffset - elementSize) / elements.stride;
    if (!fits)
      fail(index, semantic, std::to_string(accessor.count) + " elements of " + std::to_string(elementSize) +
                                " bytes (stride " + std::to_string(elements.stride) + ") from byteOffset " +
                                std::to_string(accessor.byteOffset) + " overrun " + viewName + " (" +
                                std::to_string(length) + " bytes)");
  }
  elements.data = buffer.data() + view.byteOffset + accessor.byteOffset;
  return elements;
}

std::vector<glm::vec3> AccessorReader::readVec3(int index, const std::string& semantic) {
  const tinygltf::Accessor& accessor = accessorAt(index, semantic);
  if (accessor.type != TINYGLTF_TYPE_VEC3 || accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    fail(index, semantic, std::string("has ") + typeName(accessor.type) + " of " +
                              componentName(accessor.componentType) + ", expected VEC3 of FLOAT");
  const Elements e = locate(index, accessor, semantic, 3 * sizeof(float), sizeof(glm::vec3));
  std::vector<glm::vec3> values(e.count, glm::vec3(0.0f));
  if (e.data)
    for (size_t i = 0; i < e.count; ++i) {
      const uint8_t* at = e.data + i * e.stride;
      values[i] = {load<float>(at), load<float>(at + 4), load<float>(at + 8)};
    }
  return values;
}

std::vector<glm::vec2> AccessorReader::readTexcoord(int index, const std::string& semantic) {
  const tinygltf::Accessor& accessor = accessorAt(index, semantic);
  const int c = accessor.componentType;
  const bool integer = c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  if (accessor.type != TINYGLTF_TYPE_VEC2 || !(c == TINYGLTF_COMPONENT_TYPE_FLOAT || integer))
    fail(index, semantic, std::string("has ") + typeName(accessor.type) + " of " + componentName(c) +
                              ", expected VEC2 of FLOAT, UNSIGNED_BYTE or UNSIGNED_SHORT");
  if (integer && !accessor.normalized)
    fail(index, semantic, std::string("has ") + componentName(c) + " components that are not normalized");
  const size_t componentSize = c == TINYGLTF_COMPONENT_TYPE_FLOAT            ? 4
                               : c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                                                                             : 1;
  const Elements e = locate(index, accessor, semantic, 2 * componentSize, sizeof(glm::vec2));
  std::vector<glm::vec2> values(e.count, glm::vec2(0.0f));
  if (!e.data) return values;
  for (size_t i = 0; i < e.count; ++i) {
    const uint8_t* at = e.data + i * e.stride;
    if (c == TINYGLTF_COMPONENT_TYPE_FLOAT)
      values[i] = {load<float>(at), load<float>(at + 4)};
    else if (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
      values[i] = glm::vec2(load<uint16_t>(at), load<uint16_t>(at + 2)) / 65535.0f;
    else
      values[i] = glm::vec2(at[0], at[1]) / 255.0f;
  }
  return values;
}

std::vector<uint32_t> AccessorReader::readIndices(int index) {
  const std::string semantic = "indices";
  const tinygltf::Accessor& accessor = accessorAt(index, semantic);
  const int c = accessor.componentType;
  size_t size = 0;
  if (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) size = 1;
  if (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) size = 2;
  if (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) size = 4;
  if (accessor.type != TINYGLTF_TYPE_SCALAR || size == 0)
    fail(index, semantic, std::string("has ") + typeName(accessor.type) + " of " + componentName(c) +
                              ", expected SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  const Elements e = locate(index, accessor, semantic, size, sizeof(uint32_t));
  std::vector<uint32_t> values(e.count, 0u);
  if (!e.data) return values;
  for (size_t i = 0; i < e.count; ++i) {
    const uint8_t* at = e.data + i * e.stride;
    values[i] = size == 4 ? load<uint32_t>(at) : size == 2 ? load<uint16_t>(at) : at[0];
  }
  return values;
}

}  // namespace spec::scene::gltf
