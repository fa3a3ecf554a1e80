#pragma once
// The loader's stated limits: what a glTF file may ask of memory and stack,
// checked before anything is allocated, so a hostile file gets a spec::Error
// instead of exhausting memory or the stack. Internal to the glTF loader.
#include <cstddef>
#include <cstdint>
#include <string>

namespace spec::scene::gltf {

// A scene file, and each external buffer or image it names. GLB's own length
// field is 32 bits, and tinygltf takes sizes as `unsigned int`, so 4 GiB is a
// hard ceiling; 1 GiB leaves room for the decoded copies.
constexpr uint64_t kMaxFileBytes = uint64_t(1) << 30;

// Nesting of JSON arrays and objects. tinygltf converts extras recursively and
// overflows the stack near 100,000 levels; real files need fewer than 16.
constexpr int kMaxJsonDepth = 256;

// JSON values and keys. Each costs tens of bytes once parsed, and tinygltf
// parses the text again; a scene of 100,000 nodes needs about 2 million.
constexpr uint64_t kMaxJsonValues = uint64_t(1) << 24;

// Accessor data read into the scene, summed over every read: a small file can
// name one buffer view from thousands of primitives, or give an accessor
// without a buffer view any count. A scene may read 64 MiB plus 16 bytes per
// byte of its file (byte texcoords and indices decode to 4 times their size,
// and primitives may share accessors), and never more than 1 GiB.
constexpr uint64_t kMaxDecodedBytes = uint64_t(1) << 30;
constexpr uint64_t decodedBudget(uint64_t fileBytes) {
  const uint64_t relative = (uint64_t(64) << 20) + 16 * fileBytes;
  return relative < kMaxDecodedBytes ? relative : kMaxDecodedBytes;
}

// Pixels of one decoded image (8192 x 8192, 256 MiB as RGBA8), checked from
// its header before decoding: a few kilobytes of PNG can declare gigabytes.
constexpr uint64_t kMaxImagePixels = uint64_t(1) << 26;

// Quoted file content (names, URIs, tinygltf's and the JSON parser's messages)
// is cut to this many characters, so every error stays one readable line.
constexpr size_t kMaxQuotedChars = 200;

// `text` on one line of printable characters (control characters, which a
// terminal would act on, become spaces), cut to kMaxQuotedChars with "...".
inline std::string clipped(std::string text) {
  for (char& c : text)
    if ((unsigned char)c < 0x20 || c == 0x7f) c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (text.size() > kMaxQuotedChars) text = text.substr(0, kMaxQuotedChars) + "...";
  return text;
}

}  // namespace spec::scene::gltf
