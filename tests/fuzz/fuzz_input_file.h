#pragma once
// The readers under fuzz take a path (loadGltf, readExr), so each input is
// written to one file in a private temporary folder, removed at exit.
#include <cstddef>
#include <cstdint>
#include <string>

namespace spec::fuzz {

// Writes `data` to the same file every call (its name ends in `extension`,
// for example ".glb") and returns the file's path.
std::string writeInputFile(const uint8_t* data, size_t size, const std::string& extension);

}  // namespace spec::fuzz
