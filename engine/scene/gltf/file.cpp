#include "engine/scene/gltf/file.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <exception>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "engine/base/error.h"
#include "engine/scene/gltf/json_fields.h"
#include "engine/scene/gltf/limits.h"
#include "engine/scene/gltf/read_file.h"
#include "engine/scene/gltf/tinygltf_guards.h"

namespace spec::scene::gltf {

namespace {

namespace fs = std::filesystem;

uint32_t readU32(const std::vector<uint8_t>& bytes, size_t offset) {
  uint32_t value;
  std::memcpy(&value, bytes.data() + offset, 4);  // GLB is little-endian, as is the host
  return value;
}

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;
constexpr uint32_t kChunkBin = 0x004E4942;

bool isGlb(const std::vector<uint8_t>& bytes) { return bytes.size() >= 4 && readU32(bytes, 0) == kGlbMagic; }

// Checks the GLB container and returns its JSON chunk and the length of its BIN chunk.
std::string glbJson(const std::vector<uint8_t>& bytes, const std::string& path, size_t& binLength) {
  if (bytes.size() < 20)
    fail(path, "truncated GLB: " + std::to_string(bytes.size()) + " bytes, too short for the header and a chunk");
  if (readU32(bytes, 4) != 2)
    fail(path, "GLB version " + std::to_string(readU32(bytes, 4)) + " is not supported (only 2)");
  const size_t declared = readU32(bytes, 8);
  if (declared > bytes.size())
    fail(path, "truncated GLB: the header declares " + std::to_string(declared) + " bytes but the file has " +
                   std::to_string(bytes.size()));
  if (declared < 20)  // and `declared - 20` below must not wrap around
    fail(path, "invalid GLB: the header declares " + std::to_string(declared) +
                   " bytes, too few for the header and a chunk");
  const size_t jsonLength = readU32(bytes, 12);
  if (readU32(bytes, 16) != kChunkJson) fail(path, "invalid GLB: the first chunk is not JSON");
  if (jsonLength > declared - 20)
    fail(path, "truncated GLB: the JSON chunk (" + std::to_string(jsonLength) + " bytes) runs past the end");
  binLength = 0;
  const size_t binHeader = 20 + jsonLength;
  if (declared >= binHeader + 8 && readU32(bytes, binHeader + 4) == kChunkBin) {
    binLength = readU32(bytes, binHeader);
    if (binLength > declared - binHeader - 8)
      fail(path, "truncated GLB: the BIN chunk (" + std::to_string(binLength) + " bytes) runs past the end");
  }
  return std::string(reinterpret_cast<const char*>(bytes.data() + 20), jsonLength);
}

// nlohmann's parser is iterative, so it measures the depth that tinygltf's
// recursive conversion of the same text could not survive, and counts the
// values, each of which tinygltf copies again (a 1 GiB file of "[0,0,...]"
// would take tens of gigabytes as JSON objects).
nlohmann::json parseJson(const std::string& text, const std::string& path) {
  struct TooDeep {};
  struct TooMany {};
  uint64_t values = 0;
  const auto limit = [&values](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
    using Event = nlohmann::json::parse_event_t;
    // `depth` counts the containers around the one that starts.
    if ((event == Event::object_start || event == Event::array_start) && depth >= kMaxJsonDepth) throw TooDeep{};
    if (event != Event::object_end && event != Event::array_end && ++values > kMaxJsonValues) throw TooMany{};
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit);
  } catch (const TooDeep&) {
    fail(path, "malformed glTF: JSON arrays and objects nested deeper than the loader's limit of " +
                   std::to_string(kMaxJsonDepth) + " levels");
  } catch (const TooMany&) {
    fail(path, "malformed glTF: more JSON values and keys than the loader's limit of " +
                   std::to_string(kMaxJsonValues));
  } catch (const nlohmann::json::exception& e) {
    // nlohmann's message starts with "[json.exception.parse_error.101] "; the rest is the useful part,
    // though it may quote a whole token (a data URI of megabytes).
    std::string what = e.what();
    if (const size_t bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
    fail(path, "malformed JSON: " + clipped(what));
  }
}

std::string percentDecode(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    const bool escape = uri[i] == '%' && i + 2 < uri.size() && std::isxdigit((unsigned char)uri[i + 1]) &&
                        std::isxdigit((unsigned char)uri[i + 2]);
    if (escape) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// Bytes a base64 payload decodes to (padding excluded).
size_t base64DecodedSize(const std::string& payload) {
  size_t padding = 0;
  for (size_t i = payload.size(); i > 0 && payload[i - 1] == '='; --i) ++padding;
  const size_t whole = payload.size() / 4 * 3;
  return whole - std::min({padding, size_t(2), whole});  // "=" alone decodes to nothing, not to -1
}

// Buffer sources must hold byteLength bytes: external files must exist and be
// long enough, data URIs must decode to enough bytes. tinygltf's own messages
// for these name neither the buffer nor the sizes (or quote the whole URI).
void checkBufferSources(const nlohmann::json& json, const std::string& path) {
  if (!json.contains("buffers") || !json["buffers"].is_array()) return;
  const fs::path base = fs::path(path).parent_path();
  for (size_t i = 0; i < json["buffers"].size(); ++i) {
    const nlohmann::json& buffer = json["buffers"][i];
    if (!buffer.is_object() || !buffer.contains("uri") || !buffer["uri"].is_string()) continue;
    const std::string uri = buffer["uri"].get<std::string>();
    const std::string quotedUri = "\"" + clipped(uri) + "\"";
    const bool hasLength = buffer.contains("byteLength") && buffer["byteLength"].is_number_unsigned();
    const uint64_t length = hasLength ? buffer["byteLength"].get<uint64_t>() : 0;
    const std::string name = "buffer " + std::to_string(i);
    if (uri.rfind("data:", 0) == 0) {
      const size_t comma = uri.find(',');
      if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos)
        fail(path, name + ": data URI is not base64 encoded");
      const std::string payload = uri.substr(comma + 1);
      // tinygltf's message for this quotes the URI and names no buffer.
      const size_t bad = payload.find_first_not_of(
          "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/=");
      if (bad != std::string::npos)
        fail(path, name + ": data URI holds a character that is not base64 at position " +
                       std::to_string(comma + 1 + bad));
      const size_t size = base64DecodedSize(payload);
      if (size < length)
        fail(path, name + ": data URI holds " + std::to_string(size) + " bytes, fewer than its byteLength " +
                       std::to_string(length));
      continue;
    }
    const fs::path file = base / percentDecode(uri);
    if (std::optional<std::string> reason = unreadableReason(file.string()))
      fail(path, name + ": external file " + quotedUri + (*reason == "file not found" ? " not found" : " " + *reason));
    std::error_code ec;
    const uintmax_t size = fs::file_size(file, ec);
    if (size < length)
      fail(path, name + ": " + quotedUri + " has " + std::to_string(size) + " bytes, fewer than its byteLength " +
                     std::to_string(length));
  }
}

// After loading, every buffer (whatever its source) must hold its byteLength.
void checkBufferSizes(const nlohmann::json& json, const tinygltf::Model& model, const std::string& path) {
  if (!json.contains("buffers") || !json["buffers"].is_array()) return;
  for (size_t i = 0; i < json["buffers"].size() && i < model.buffers.size(); ++i) {
    const nlohmann::json& buffer = json["buffers"][i];
    if (!buffer.is_object() || !buffer.contains("byteLength") || !buffer["byteLength"].is_number_unsigned()) continue;
    const uint64_t length = buffer["byteLength"].get<uint64_t>();
    if (model.buffers[i].data.size() < length)
      fail(path, "buffer " + std::to_string(i) + " holds " + std::to_string(model.buffers[i].data.size()) +
                     " bytes, fewer than its byteLength " + std::to_string(length));
  }
}

// tinygltf decodes an image's data URI and then takes the address of its
// first byte, which throws std::out_of_range when there is none.
void checkImageSources(const nlohmann::json& json, const std::string& path) {
  if (!json.contains("images") || !json["images"].is_array()) return;
  for (size_t i = 0; i < json["images"].size(); ++i) {
    const nlohmann::json& image = json["images"][i];
    if (!image.is_object() || !image.contains("uri") || !image["uri"].is_string()) continue;
    const std::string uri = image["uri"].get<std::string>();
    const size_t comma = uri.find(',');
    if (uri.rfind("data:", 0) == 0 && (comma == std::string::npos || base64DecodedSize(uri.substr(comma + 1)) == 0))
      fail(path, "image " + std::to_string(i) + ": data URI holds no bytes");
  }
}

}  // namespace

LoadedModel readModel(const std::string& path) {
  const std::vector<uint8_t> bytes = readRegularFile(path, path);
  if (bytes.empty()) fail(path, "the file is empty");
  const bool binary = isGlb(bytes);
  size_t binLength = 0;
  const nlohmann::json json =
      parseJson(binary ? glbJson(bytes, path, binLength)
                       : std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                path);
  if (!json.is_object()) fail(path, "malformed glTF: the top-level JSON value is not an object");
  checkJsonFields(json, path);
  checkBufferSources(json, path);
  checkImageSources(json, path);

  tinygltf::TinyGLTF loader;
  loader.SetStoreOriginalJSONForExtrasAndExtensions(true);  // node extras are read as JSON
  TinygltfGuards guards(path);
  guards.install(loader);
  LoadedModel loaded;
  loaded.fileBytes = bytes.size();
  tinygltf::Model& model = loaded.model;
  std::string error, warning;
  const std::string base = fs::path(path).parent_path().string();
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(), unsigned(bytes.size()), base)
                : loader.LoadASCIIFromString(&model, &error, &warning, reinterpret_cast<const char*>(bytes.data()),
                                             unsigned(bytes.size()), base);
  } catch (const std::exception& e) {
    // The checks above are meant to leave tinygltf nothing to throw on; should
    // one be missing, the user still gets a line that names the file.
    fail(path, "tinygltf failed on the file: " + clipped(e.what()));
  }
  guards.rethrowRefusal();
  if (!ok) fail(path, clipped(error.empty() ? "tinygltf could not load the file" : error));
  checkBufferSizes(json, model, path);
  return loaded;
}

}  // namespace spec::scene::gltf
