#include "engine/scene/gltf/tinygltf_guards.h"

#include <sys/stat.h>

#include <stb/stb_image.h>

#include "engine/base/error.h"
#include "engine/scene/gltf/limits.h"
#include "engine/scene/gltf/read_file.h"

namespace spec::scene::gltf {

void TinygltfGuards::install(tinygltf::TinyGLTF& loader) {
  tinygltf::FsCallbacks callbacks{};
  callbacks.FileExists = &TinygltfGuards::exists;
  callbacks.ExpandFilePath = &tinygltf::ExpandFilePath;  // returns the path as it is
  callbacks.ReadWholeFile = &TinygltfGuards::read;
  callbacks.WriteWholeFile = &tinygltf::WriteWholeFile;  // never called while loading
  callbacks.user_data = this;
  loader.SetFsCallbacks(callbacks);
  loader.SetImageLoader(&TinygltfGuards::loadImage, this);
}

void TinygltfGuards::rethrowRefusal() const {
  if (refusal_) throw Error(*refusal_);
}

void TinygltfGuards::refuse(const std::string& message) {
  if (!refusal_) refusal_ = message;
}

// tinygltf's own check opens the file, which blocks on a FIFO; stat does not.
bool TinygltfGuards::exists(const std::string& path, void*) {
  struct stat status {};
  return ::stat(path.c_str(), &status) == 0;
}

bool TinygltfGuards::read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* self) {
  TinygltfGuards& guards = *static_cast<TinygltfGuards*>(self);
  try {
    *out = readRegularFile(path, guards.scenePath_ + ": external file \"" + clipped(path) + "\"");
    return true;
  } catch (const Error& e) {
    guards.refuse(e.what());
    if (err) *err = e.what();
    return false;
  }
}

bool TinygltfGuards::loadImage(tinygltf::Image* image, int index, std::string* err, std::string* warn, int width,
                               int height, const unsigned char* bytes, int size, void* self) {
  TinygltfGuards& guards = *static_cast<TinygltfGuards*>(self);
  int w = 0, h = 0, channels = 0;
  // stbi_info reads only the header; an image it cannot measure is left to
  // tinygltf, whose decoder then fails on it in the same way.
  if (stbi_info_from_memory(bytes, size, &w, &h, &channels) && uint64_t(w) * uint64_t(h) > kMaxImagePixels) {
    const std::string message = guards.scenePath_ + ": image " + std::to_string(index) + ": " + std::to_string(w) +
                                " x " + std::to_string(h) + " pixels exceed the loader's limit of " +
                                std::to_string(kMaxImagePixels) + " pixels";
    guards.refuse(message);
    if (err) *err = message;
    return false;
  }
  return tinygltf::LoadImageData(image, index, err, warn, width, height, bytes, size, nullptr);
}

}  // namespace spec::scene::gltf
