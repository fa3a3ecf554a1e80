#pragma once
// The built-in sample scene and small scenes for tests, built in code so that
// hosts and tests need no files.
#include "engine/scene/scene.h"

namespace spec::scene {

// A room (floor and walls of different diffuse colours) with a table, the
// mirror teapot body (the reflector: baseColor 0.95, metallic 1, roughness 0,
// shape Mesh, centre on its axis inside the body), its handle, spout and knob as
// rough non-reflector instances, boxes, spheres and a torus around it (one small
// sphere touches the body), a point light and a spot light inside the room and
// a directional light, and cameras: cameras[0] ("default") sees the teapot and
// its neighbours, followed by "overview" and "closeup".
// About 50k-150k triangles at the default tessellation.
Scene makeBuiltinScene();

// The world-space point where the built-in scene's touching sphere meets the
// teapot body (for tests of contact handling).
glm::vec3 builtinSceneContactPoint();

// A perfect-mirror sphere (reflector, shape Sphere, centre = sphere centre)
// of `radius` centred at `center`, above a diffuse ground plane at y = 0, with
// a point light, a directional light, a small coloured box and a camera.
Scene makeMirrorSphereScene(float radius = 1.0f, glm::vec3 center = glm::vec3(0.0f, 1.5f, 0.0f));

}  // namespace spec::scene
