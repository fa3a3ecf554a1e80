#pragma once
// The scenes of the reflection image-diff tests, each showing what the exact
// method is for (paper figures 1, 8, 9 and 11), with the reflector setups the
// exact method uses and the camera they are seen from. Built in code.
#include <string>
#include <vector>

#include "engine/scene/scene.h"
#include "samples/host/reflector_setup.h"

namespace spec::passes_test {

struct TestScene {
  std::string name;
  scene::Scene scene;
  scene::Camera camera;
  std::vector<reflection::ReflectorSetup> reflectors;
};

// A small sphere touching a mirror sphere (contact; paper figure 1).
TestScene contactScene();
// Coarse objects touching a mirror sphere: a 12-triangle box and a
// 20-triangle icosahedron, each with a corner inside the sphere, whose
// reflections end inside their triangles (at the contact and at the mirror's
// contour seen from the eye).
TestScene coarseContactScene();
// A kettle-like ellipsoid mirror resting on the floor with a box, a sphere and
// a torus a few centimetres from its surface (paper figure 8).
TestScene closeObjectsScene();
// The teapot's body as a mesh reflector (solved through the cube map of r traced
// from the mesh), with a ball touching it and a box beside it (paper figure 8).
TestScene teapotScene();
// A box between the eye and the mirror, off to one side, whose red back face
// (turned towards the mirror) only the reflection shows (paper figure 9).
TestScene hiddenBackScene();
// A concave hemispherical bowl (open mesh, inner face reflecting, solved as the
// inside of its sphere clipped to the mesh's bounds, reflectorSetup's clip)
// with a small sphere near its bottom (near zone) and a
// box beyond its centre of curvature (far zone) (paper section 4.4, figure 11).
TestScene bowlScene();
// The contact scene with a pillar standing between the eye and the mirror,
// hiding a vertical band of it: the pillar is the scene's last instance, so
// contactScene() is the same view without it.
TestScene occludedMirrorScene();
// A mirror sphere with a smooth horn (a star-shaped mesh reflector, not
// convex) pointing a little above the eye, and a glowing decal lying just
// above the part of the sphere that the horn hides: the decal's reflection
// lies there, where the eye cannot see it (the reflector occludes itself).
// The decal is the scene's last instance.
TestScene selfOccludingScene();
// Two mirror spheres side by side with a box between them: each reflector gets
// its own mask, solve and passes, and each shows the other (with its direct
// shading only, after the one bounce both renderers follow).
TestScene twoMirrorsScene();

}  // namespace spec::passes_test
