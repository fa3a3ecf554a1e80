#pragma once
// What tinygltf may read and decode on its own: every external file it opens
// goes through readRegularFile, and every image is measured from its header
// before it is decoded (kMaxImagePixels). tinygltf turns a failed read into a
// message that loses the reason (or into a mere warning, for images), so the
// first refusal is kept here and rethrown once tinygltf returns. Internal to
// the glTF loader.
#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace spec::scene::gltf {

class TinygltfGuards {
 public:
  explicit TinygltfGuards(std::string scenePath) : scenePath_(std::move(scenePath)) {}
  TinygltfGuards(const TinygltfGuards&) = delete;
  TinygltfGuards& operator=(const TinygltfGuards&) = delete;

  // Installs the file and image callbacks; this object must outlive `loader`'s use.
  void install(tinygltf::TinyGLTF& loader);
  // Throws the first refusal as spec::Error, if there was one.
  void rethrowRefusal() const;

 private:
  static bool exists(const std::string& path, void* self);
  static bool read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* self);
  static bool loadImage(tinygltf::Image* image, int index, std::string* err, std::string* warn, int width,
                        int height, const unsigned char* bytes, int size, void* self);
  void refuse(const std::string& message);

  std::string scenePath_;
  std::optional<std::string> refusal_;
};

}  // namespace spec::scene::gltf
