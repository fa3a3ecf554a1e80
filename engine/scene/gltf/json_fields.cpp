#include "engine/scene/gltf/json_fields.h"

#include <cstdint>
#include <limits>

#include <nlohmann/json.hpp>

#include "engine/base/error.h"
#include "engine/scene/gltf/convert.h"
#include "engine/scene/gltf/limits.h"

namespace spec::scene::gltf {

namespace {

using nlohmann::json;

constexpr uint64_t kMaxInt = uint64_t(std::numeric_limits<int32_t>::max());

// The checks for one file; `where` names the object being checked ("accessor 3").
class FieldChecker {
 public:
  FieldChecker(const json& root, const std::string& path) : root_(root), path_(path) {}

  void run() {
    index(root_, "scene", "", "scenes");
    each(root_, "scenes", "scene", [&](const json& o, const std::string& w) { indices(o, "nodes", w, "nodes"); });
    each(root_, "nodes", "node", [&](const json& o, const std::string& w) { node(o, w); });
    each(root_, "buffers", "buffer", [&](const json& o, const std::string& w) {
      unsignedInteger(o, "byteLength", w, 1, kMaxFileBytes);  // tinygltf crashes on a GLB buffer of 0 bytes
    });
    each(root_, "bufferViews", "bufferView", [&](const json& o, const std::string& w) { bufferView(o, w); });
    each(root_, "accessors", "accessor", [&](const json& o, const std::string& w) { accessor(o, w); });
    each(root_, "meshes", "mesh", [&](const json& o, const std::string& w) { mesh(o, w); });
    each(root_, "materials", "material", [&](const json& o, const std::string& w) { material(o, w); });
    each(root_, "textures", "texture", [&](const json& o, const std::string& w) {
      index(o, "sampler", w, "samplers");
      index(o, "source", w, "images");
    });
    each(root_, "images", "image", [&](const json& o, const std::string& w) { index(o, "bufferView", w, "bufferViews"); });
    each(root_, "samplers", "sampler", [&](const json& o, const std::string& w) {
      for (const char* key : {"magFilter", "minFilter", "wrapS", "wrapT"}) unsignedInteger(o, key, w, 0, kMaxInt);
    });
    each(root_, "cameras", "camera", [&](const json& o, const std::string& w) {
      if (const json* p = object(o, "perspective", w))
        for (const char* key : {"yfov", "znear", "zfar", "aspectRatio"}) number(*p, key, w + " perspective");
      if (const json* p = object(o, "orthographic", w))
        for (const char* key : {"xmag", "ymag", "znear", "zfar"}) number(*p, key, w + " orthographic");
    });
    each(root_, "skins", "skin", [&](const json& o, const std::string& w) {
      index(o, "inverseBindMatrices", w, "accessors");
      index(o, "skeleton", w, "nodes");
      indices(o, "joints", w, "nodes");
    });
    each(root_, "animations", "animation", [&](const json& o, const std::string& w) { animation(o, w); });
    if (const json* lights = punctualLights())
      each(*lights, "lights", "light", [&](const json& o, const std::string& w) { light(o, w); });
  }

 private:
  // `where` is empty for the file's top-level properties.
  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    spec::fail(path_, where.empty() ? problem : where + ": " + problem);
  }

  static std::string shown(const json& value) { return clipped(value.dump()); }

  // root.extensions.KHR_lights_punctual, when it is an object.
  const json* punctualLights() const {
    const json* extensions = object(root_, "extensions", "");
    return extensions ? object(*extensions, "KHR_lights_punctual", "extensions") : nullptr;
  }

  // The length of the top-level array `array` (for "lights", KHR_lights_punctual's); 0 when absent.
  size_t count(const char* array) const {
    const json* parent = &root_;
    if (std::string(array) == "lights") parent = punctualLights();
    if (!parent) return 0;
    auto it = parent->find(array);
    return it != parent->end() && it->is_array() ? it->size() : 0;
  }

  template <typename Check>
  void each(const json& parent, const char* array, const char* kind, Check check) const {
    auto it = parent.find(array);
    if (it == parent.end()) return;
    if (!it->is_array()) fail(array, shown(*it) + " is not an array");
    for (size_t i = 0; i < it->size(); ++i) {
      const json& element = (*it)[i];
      const auto name = element.is_object() ? element.find("name") : element.end();
      const std::string where =
          describe(kind, i, name != element.end() && name->is_string() ? name->get<std::string>() : "");
      if (!element.is_object()) fail(where, "is not an object");
      check(element, where);
    }
  }

  const json* object(const json& o, const char* key, const std::string& where) const {
    auto it = o.find(key);
    if (it == o.end()) return nullptr;
    if (!it->is_object()) fail(where, std::string(key) + " " + shown(*it) + " is not an object");
    return &*it;
  }

  // An exact non-negative integer: not 1.0 or 1e20 (tinygltf drops or truncates those), not -1.
  uint64_t integerValue(const json& value, const std::string& field, const std::string& where) const {
    if (!value.is_number_integer()) fail(where, field + " " + shown(value) + " is not an integer");
    if (!value.is_number_unsigned()) fail(where, field + " " + shown(value) + " is negative");
    return value.get<uint64_t>();
  }

  void unsignedInteger(const json& o, const char* key, const std::string& where, uint64_t min, uint64_t max) const {
    auto it = o.find(key);
    if (it == o.end()) return;
    const uint64_t v = integerValue(*it, key, where);
    if (v < min) fail(where, std::string(key) + " " + shown(*it) + " is below the minimum " + std::to_string(min));
    if (v > max)
      fail(where, std::string(key) + " " + shown(*it) +
                      (max == kMaxFileBytes ? " exceeds the loader's limit of " : " is above the maximum ") +
                      std::to_string(max));
  }

  void oneOf(const json& o, const char* key, const std::string& where, std::initializer_list<uint64_t> allowed) const {
    auto it = o.find(key);
    if (it == o.end()) return;
    const uint64_t v = integerValue(*it, key, where);
    for (uint64_t a : allowed)
      if (v == a) return;
    fail(where, std::string(key) + " " + shown(*it) + " is not a valid value");
  }

  // An index below `size`; `of` names what it indexes ("bufferViews").
  void indexValue(const json& value, const std::string& field, const std::string& where, size_t size,
                  const std::string& of) const {
    if (integerValue(value, field, where) >= size)
      fail(where, field + " " + shown(value) + " is out of range (the file has " + std::to_string(size) + " " + of + ")");
  }

  // An index into the top-level array `target`.
  void index(const json& o, const char* key, const std::string& where, const char* target) const {
    if (auto it = o.find(key); it != o.end()) indexValue(*it, key, where, count(target), target);
  }

  void indices(const json& o, const char* key, const std::string& where, const char* target) const {
    auto it = o.find(key);
    if (it == o.end()) return;
    if (!it->is_array()) fail(where, std::string(key) + " " + shown(*it) + " is not an array");
    for (size_t i = 0; i < it->size(); ++i)
      indexValue((*it)[i], std::string(key) + "[" + std::to_string(i) + "]", where, count(target), target);
  }

  void number(const json& o, const char* key, const std::string& where) const {
    auto it = o.find(key);
    if (it != o.end() && !it->is_number()) fail(where, std::string(key) + " " + shown(*it) + " is not a number");
  }

  // An array of numbers, of `length` numbers unless it is 0.
  void numbers(const json& o, const char* key, const std::string& where, size_t length) const {
    auto it = o.find(key);
    if (it == o.end()) return;
    bool valid = it->is_array() && (length == 0 || it->size() == length);
    for (size_t i = 0; valid && i < it->size(); ++i) valid = (*it)[i].is_number();
    if (!valid)
      fail(where, std::string(key) + " " + shown(*it) + " is not an array of " +
                      (length ? std::to_string(length) + " " : std::string()) + "numbers");
  }

  void textureInfo(const json& o, const char* key, const std::string& where) const {
    const json* info = object(o, key, where);
    if (!info) return;
    const std::string w = where + " " + key;
    index(*info, "index", w, "textures");
    unsignedInteger(*info, "texCoord", w, 0, kMaxInt);
    number(*info, "scale", w);
    number(*info, "strength", w);
  }

  void node(const json& o, const std::string& where) const {
    index(o, "camera", where, "cameras");
    index(o, "skin", where, "skins");
    index(o, "mesh", where, "meshes");
    indices(o, "children", where, "nodes");
    numbers(o, "matrix", where, 16);
    numbers(o, "rotation", where, 4);
    numbers(o, "scale", where, 3);
    numbers(o, "translation", where, 3);
    numbers(o, "weights", where, 0);
    if (const json* extensions = object(o, "extensions", where))
      if (const json* lights = object(*extensions, "KHR_lights_punctual", where))
        index(*lights, "light", where, "lights");
  }

  void mesh(const json& o, const std::string& where) const {
    numbers(o, "weights", where, 0);
    each(o, "primitives", (where + " primitive").c_str(), [&](const json& p, const std::string& w) {
      if (const json* attributes = object(p, "attributes", w))
        for (auto it = attributes->begin(); it != attributes->end(); ++it)
          indexValue(*it, clipped(it.key()) + " accessor", w, count("accessors"), "accessors");
      index(p, "indices", w, "accessors");
      index(p, "material", w, "materials");
      unsignedInteger(p, "mode", w, 0, 6);
      each(p, "targets", (w + " target").c_str(), [&](const json& t, const std::string& tw) {
        for (auto it = t.begin(); it != t.end(); ++it)
          indexValue(*it, clipped(it.key()) + " accessor", tw, count("accessors"), "accessors");
      });
    });
  }

  void accessor(const json& o, const std::string& where) const {
    index(o, "bufferView", where, "bufferViews");
    unsignedInteger(o, "byteOffset", where, 0, kMaxFileBytes);
    oneOf(o, "componentType", where, {5120, 5121, 5122, 5123, 5125, 5126});
    unsignedInteger(o, "count", where, 1, kMaxFileBytes);
    numbers(o, "max", where, 0);
    numbers(o, "min", where, 0);
    if (const json* sparse = object(o, "sparse", where)) {
      const std::string w = where + " sparse";
      unsignedInteger(*sparse, "count", w, 1, kMaxFileBytes);
      for (const char* part : {"indices", "values"})
        if (const json* p = object(*sparse, part, w)) {
          index(*p, "bufferView", w + " " + part, "bufferViews");
          unsignedInteger(*p, "byteOffset", w + " " + part, 0, kMaxFileBytes);
          oneOf(*p, "componentType", w + " " + part, {5121, 5123, 5125});
        }
    }
  }

  void bufferView(const json& o, const std::string& where) const {
    index(o, "buffer", where, "buffers");
    unsignedInteger(o, "byteOffset", where, 0, kMaxFileBytes);
    unsignedInteger(o, "byteLength", where, 1, kMaxFileBytes);
    unsignedInteger(o, "byteStride", where, 4, 252);  // glTF's bounds
    unsignedInteger(o, "target", where, 0, kMaxInt);
    // tinygltf reads an image's bytes from its view without this check.
    auto buffer = o.find("buffer"), length = o.find("byteLength");
    if (buffer == o.end() || length == o.end()) return;  // tinygltf reports missing required fields
    const json& b = root_["buffers"][buffer->get<size_t>()];
    if (!b.contains("byteLength") || !b["byteLength"].is_number_unsigned()) return;
    const uint64_t offset = o.value("byteOffset", uint64_t(0)), end = offset + length->get<uint64_t>();
    const uint64_t bufferLength = b["byteLength"].get<uint64_t>();
    if (end > bufferLength)
      spec::fail(path_, where + " (bytes " + std::to_string(offset) + " to " + std::to_string(end) +
                            ") lies outside buffer " + std::to_string(buffer->get<size_t>()) + " (" +
                            std::to_string(bufferLength) + " bytes)");
  }

  void material(const json& o, const std::string& where) const {
    if (const json* pbr = object(o, "pbrMetallicRoughness", where)) {
      const std::string w = where + " pbrMetallicRoughness";
      numbers(*pbr, "baseColorFactor", w, 4);
      number(*pbr, "metallicFactor", w);
      number(*pbr, "roughnessFactor", w);
      textureInfo(*pbr, "baseColorTexture", w);
      textureInfo(*pbr, "metallicRoughnessTexture", w);
    }
    textureInfo(o, "normalTexture", where);
    textureInfo(o, "occlusionTexture", where);
    textureInfo(o, "emissiveTexture", where);
    numbers(o, "emissiveFactor", where, 3);
    number(o, "alphaCutoff", where);
  }

  void animation(const json& o, const std::string& where) const {
    auto samplers = o.find("samplers");
    const size_t samplerCount = samplers != o.end() && samplers->is_array() ? samplers->size() : 0;
    each(o, "channels", (where + " channel").c_str(), [&](const json& c, const std::string& w) {
      if (auto it = c.find("sampler"); it != c.end()) indexValue(*it, "sampler", w, samplerCount, "animation samplers");
      if (const json* target = object(c, "target", w)) index(*target, "node", w + " target", "nodes");
    });
    each(o, "samplers", (where + " sampler").c_str(), [&](const json& s, const std::string& w) {
      index(s, "input", w, "accessors");
      index(s, "output", w, "accessors");
    });
  }

  void light(const json& o, const std::string& where) const {
    numbers(o, "color", where, 3);
    number(o, "intensity", where);
    number(o, "range", where);
    if (const json* spot = object(o, "spot", where)) {
      number(*spot, "innerConeAngle", where + " spot");
      number(*spot, "outerConeAngle", where + " spot");
    }
  }

  const json& root_;
  const std::string& path_;
};

}  // namespace

void checkJsonFields(const nlohmann::json& gltf, const std::string& path) { FieldChecker(gltf, path).run(); }

}  // namespace spec::scene::gltf
