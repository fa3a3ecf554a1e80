#pragma once
// Reading the scene file and the files it names (external buffers, images):
// only regular files of at most kMaxFileBytes, refused before any read, so a
// FIFO cannot block the loader and /dev/zero cannot exhaust memory. Internal
// to the glTF loader.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace spec::scene::gltf {

// Why `path` cannot be read as a regular file of at most kMaxFileBytes
// ("file not found", "is a FIFO, not a regular file", "is 2147483648 bytes,
// over the loader's limit of ..."), or nothing when it can.
std::optional<std::string> unreadableReason(const std::string& path);

// The whole file. Throws spec::Error("<input>: <problem>"), with `input`
// naming the file in the message.
std::vector<uint8_t> readRegularFile(const std::string& path, const std::string& input);

}  // namespace spec::scene::gltf
