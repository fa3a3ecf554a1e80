#pragma once
// The host-facing solve behind `specular solve`: every scene vertex's
// reflection in every reflector of the scene, on the GPU or the CPU twin.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include "engine/gpu/vulkan_api.h"

#include "engine/scene/scene.h"
#include "reflection/solver/reflector_model.h"
#include "reflection/solver/solver_options.h"

namespace spec::gpu {
struct Context;
}

namespace spec::reflection {

struct VertexReflection {
  uint32_t reflector = 0;  // instance index of the reflector
  uint32_t instance = 0;   // instance the vertex belongs to
  uint32_t mesh = 0;       // its mesh index
  uint32_t vertex = 0;     // index into Mesh::vertices
  glm::vec3 position{0.0f};  // the vertex, world space
  glm::vec3 point{0.0f};     // P on the reflector, world space
  float pathLength = 0.0f;   // |PV|
  uint32_t iterations = 0;
  SolverStatus status = SolverStatus::InvalidInput;
};

struct SceneSolve {
  std::vector<VertexReflection> vertices;  // reflector by reflector, instance order, vertex order
  double gpuMilliseconds = 0.0;            // summed over the reflectors' dispatches; 0 on the CPU
};

// The solver's model of one reflector: closed form for Sphere and Ellipsoid
// shapes, a cube map of `cubeMapFaceSize` built from the mesh (Embree) for Mesh.
ReflectorModel reflectorModel(const scene::Scene& scene, const ReflectorSurface& surface,
                              uint32_t cubeMapFaceSize = 256);

// Solves, for each reflector, every vertex of every other instance. On the GPU
// it uses `gpu` and `pool` when given, else a context of its own (validation
// off). Throws spec::Error for bad options, a scene without reflectors, or a
// reflector the solver cannot describe (O outside, a mesh not star-shaped).
SceneSolve solveScene(const scene::Scene& scene, const scene::Camera& camera, uint32_t width, uint32_t height,
                      const SolverOptions& options, const gpu::Context* gpu = nullptr,
                      VkCommandPool pool = VK_NULL_HANDLE, uint32_t cubeMapFaceSize = 256);

}  // namespace spec::reflection
