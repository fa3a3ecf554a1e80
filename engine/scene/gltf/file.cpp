#include "engine/scene/gltf/file.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "engine/base/error.h"

namespace spec::scene::gltf {

namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> readBytes(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(path, "file not found");
  if (fs::is_directory(path, ec)) fail(path, "is a directory, not a glTF file");
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path, "cannot be opened for reading");
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(file), {});
}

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

nlohmann::json parseJson(const std::string& text, const std::string& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // nlohmann's message starts with "[json.exception.parse_error.101] "; the rest is the useful part.
    std::string what = e.what();
    if (const size_t bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
    fail(path, "malformed JSON: " + what);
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
  return payload.size() / 4 * 3 - std::min<size_t>(padding, 2);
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
    const bool hasLength = buffer.contains("byteLength") && buffer["byteLength"].is_number_unsigned();
    const uint64_t length = hasLength ? buffer["byteLength"].get<uint64_t>() : 0;
    const std::string name = "buffer " + std::to_string(i);
    if (uri.rfind("data:", 0) == 0) {
      const size_t comma = uri.find(',');
      if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos)
        fail(path, name + ": data URI is not base64 encoded");
      const size_t size = base64DecodedSize(uri.substr(comma + 1));
      if (size < length)
        fail(path, name + ": data URI holds " + std::to_string(size) + " bytes, fewer than its byteLength " +
                       std::to_string(length));
      continue;
    }
    const fs::path file = base / percentDecode(uri);
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) fail(path, name + ": external file \"" + uri + "\" not found");
    const uintmax_t size = fs::file_size(file, ec);
    if (size < length)
      fail(path, name + ": \"" + uri + "\" has " + std::to_string(size) + " bytes, fewer than its byteLength " +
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

// tinygltf's messages may span lines and quote whole data URIs; ours are one
// line of reasonable length.
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  constexpr size_t kMaxLength = 300;
  if (text.size() > kMaxLength) text = text.substr(0, kMaxLength) + "...";
  return text;
}

}  // namespace

tinygltf::Model readModel(const std::string& path) {
  const std::vector<uint8_t> bytes = readBytes(path);
  if (bytes.empty()) fail(path, "the file is empty");
  const bool binary = isGlb(bytes);
  size_t binLength = 0;
  const nlohmann::json json =
      parseJson(binary ? glbJson(bytes, path, binLength)
                       : std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                path);
  if (!json.is_object()) fail(path, "malformed glTF: the top-level JSON value is not an object");
  checkBufferSources(json, path);

  tinygltf::TinyGLTF loader;
  loader.SetStoreOriginalJSONForExtrasAndExtensions(true);  // node extras are read as JSON
  tinygltf::Model model;
  std::string error, warning;
  const std::string base = fs::path(path).parent_path().string();
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(),
                                                       unsigned(bytes.size()), base)
                         : loader.LoadASCIIFromString(&model, &error, &warning,
                                                      reinterpret_cast<const char*>(bytes.data()),
                                                      unsigned(bytes.size()), base);
  if (!ok) fail(path, oneLine(error.empty() ? "tinygltf could not load the file" : error));
  checkBufferSizes(json, model, path);
  return model;
}

}  // namespace spec::scene::gltf
