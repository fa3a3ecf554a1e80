#pragma once
// The scene and camera options shared by `render` and `solve`:
//   --scene FILE.gltf|FILE.glb|builtin
//   --eye X,Y,Z --target X,Y,Z --up X,Y,Z --fov DEG | --camera NAME
#include <functional>
#include <string>
#include <vector>

#include "engine/scene/scene.h"
#include "samples/specular/arguments.h"

namespace spec::cli {

// Option names these helpers read, for building an Arguments parser.
std::vector<std::string> sceneOptionNames();
// The help text lines for those options.
std::string sceneOptionsHelp();

scene::Scene loadSceneFromArguments(const Arguments& args);

// Runs `work` on the loaded scene; a spec::Error it throws that does not
// already start with the --scene file's name gets it in front, so errors found
// after loading (scene packing, reflector fitting, the solver) name the file
// as the loader's own do. The built-in scene has no file and is left as is.
void namingSceneFile(const Arguments& args, const std::function<void()>& work);
// The scene's camera named by --camera, else its first camera (or one that
// frames the scene), with --eye/--target/--up/--fov applied on top.
scene::Camera cameraFromArguments(const Arguments& args, const scene::Scene& scene);

}  // namespace spec::cli
