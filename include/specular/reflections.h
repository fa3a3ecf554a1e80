/*
 * specular/reflections.h: the public API of the specular reflection module.
 *
 * Accurate specular reflections on curved reflectors (Roger, Holzschuch,
 * Sillion, EG 2006) recorded into a host engine's own Vulkan 1.3 frame: for
 * every vertex V of every instance the host draws and every reflector, the
 * module solves on the GPU for the point P of the reflector where the optical
 * path |EP| + |PV| is extremal, draws the reflected scene at those points and
 * adds it to the reflector's pixels of the host's colour target.
 *
 * A plain C99 header (it compiles as C++ too): any engine, any language with
 * a C FFI can call it, and no C++ type crosses the boundary. It depends only on
 * the Vulkan headers.
 *
 * What a host does, in order:
 *   1. specularQueryRequirements(instance, physicalDevice) before creating the
 *      device; enable what it lists (specularEnableRequiredFeatures helps).
 *   2. specularCreateContext on its own device, with its frames in flight (N)
 *      and its target formats.
 *   3. specularCreateMesh for each vertex/index buffer pair it draws (buffers
 *      by reference, never copied); specularCreateReflectorShape once per
 *      reflector shape (an analytic sphere/ellipsoid, or a mesh whose cube map
 *      of r(d) is built then, not when it moves).
 *   4. Every frame, after its opaque pass wrote colour and the mask source
 *      (depth or an id image), and after waiting for the fence of the frame
 *      slot it reuses: specularRecordFrame(ctx, cmd, &frame) with this frame's
 *      camera, instances, reflectors, lights and shadow maps. Then it submits.
 *   5. At the end: wait for the device to be idle, destroy meshes, shapes and
 *      the context.
 *
 * Thread safety: specularGetVersion, specularResultName,
 * specularQueryRequirements and specularEnableRequiredFeatures may be called
 * from any thread at any time. Every call that takes a SpecularContext (or an
 * object created from it) must be externally synchronized on that context, as
 * Vulkan requires for a VkCommandPool: one thread at a time per context.
 * Different contexts are independent. The command buffer passed to a call
 * must be in the recording state and externally synchronized as Vulkan says.
 *
 * Errors: every call returns a SpecularResult; nothing throws across the
 * boundary. On failure the outputs are left null/zero, nothing was recorded
 * into a command buffer that the host must undo (a failed
 * specularRecordFrame records nothing), and the log callback (if any) gets one
 * line naming the input and the problem. Out of device memory (the context's
 * deviceMemoryBudget, or the device itself) is
 * SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY, its line naming what was being
 * allocated and its size (e.g. "frame slot 0, reflector 2: solver results of
 * 76800 world vertices (2457600 bytes): ..."); nothing leaks, and the context
 * stays usable: a later frame that fits records normally. A frame whose
 * per-vertex buffers exceed the device's maxStorageBufferRange fails the same
 * way, naming the byte size.
 *
 * ---------------------------------------------------------------------------
 * Conventions
 * ---------------------------------------------------------------------------
 * - Matrices: float[16], column-major (GLM's memory layout, element [c*4 + r]
 *   is column c, row r), acting on column vectors (p' = M * p).
 * - Clip space: Vulkan's: x right, y down in the framebuffer, depth 0 at the
 *   near plane and 1 at the far plane (GLM with GLM_FORCE_DEPTH_ZERO_TO_ONE
 *   and a projection whose [1][1] is negated, or any equivalent). Reversed Z
 *   (near = 1) is not supported by this version: specularRecordFrame returns
 *   SPECULAR_ERROR_INVALID_ARGUMENT when the projection maps the near plane
 *   beyond the far one.
 * - Projection: perspective (a pinhole camera); the solver's stopping rule
 *   measures steps in pixels from projection[0], projection[5] and the extent.
 * - Units: world units are the host's; lights are KHR_lights_punctual (point
 *   and spot intensity in candela, directional in lux), radiance is linear.
 * - Depth direction of the host's depth image (mask source DEPTH): smaller is
 *   nearer, as its own LESS / LESS_OR_EQUAL depth test wrote it.
 * - Transforms: an instance's objectToWorld may be any invertible affine
 *   matrix. An analytic reflector's (SPHERE, ELLIPSOID) may be any invertible
 *   affine matrix that does not shear the shape's axes (a node's TRS with the
 *   ellipsoid's axes along the node's): its image is an ellipsoid, solved in
 *   closed form in world space each frame. A MESH reflector's must be a
 *   similarity (rotation, translation, one uniform positive scale, no
 *   mirroring): it is solved in its own space, where its cube map of r(d) was
 *   built, and the answers are mapped back to world space.
 *
 * ---------------------------------------------------------------------------
 * Inputs and outputs of specularRecordFrame (the GPU resources it touches)
 * ---------------------------------------------------------------------------
 * Resource           | R/W | layout on entry = on exit        | first/last stage and access     | usage flags the host must set
 * -------------------+-----+----------------------------------+---------------------------------+------------------------------
 * mesh vertex buffer | R   | (buffer)                         | COMPUTE_SHADER, VERTEX_SHADER:  | STORAGE_BUFFER
 *                    |     |                                  | SHADER_STORAGE_READ             |
 * mesh index buffer  | R   | (buffer)                         | COMPUTE_SHADER, VERTEX_SHADER:  | STORAGE_BUFFER
 *                    |     |                                  | SHADER_STORAGE_READ             |
 * colour target      | R+W | COLOR_ATTACHMENT_OPTIMAL         | COLOR_ATTACHMENT_OUTPUT:        | COLOR_ATTACHMENT; the format
 *                    |     |   (both)                         | COLOR_ATTACHMENT_READ|WRITE     | needs COLOR_ATTACHMENT_BLEND
 * mask: depth image  | R   | SHADER_READ_ONLY_OPTIMAL or      | FRAGMENT_SHADER:                | SAMPLED; a view of the depth
 *                    |     |   DEPTH_(STENCIL_)READ_ONLY_OPT. | SHADER_SAMPLED_READ             | aspect only
 * mask: id image     | R   | SHADER_READ_ONLY_OPTIMAL or      | FRAGMENT_SHADER:                | SAMPLED; R32_UINT
 *                    |     |   GENERAL                        | SHADER_SAMPLED_READ             |
 * shadow-map array   | R   | SHADER_READ_ONLY_OPTIMAL or      | FRAGMENT_SHADER:                | SAMPLED; a 2D-array view of
 *                    |     |   DEPTH_(STENCIL_)READ_ONLY_OPT. | SHADER_SAMPLED_READ             | the depth aspect
 * base colour images | R   | SHADER_READ_ONLY_OPTIMAL         | FRAGMENT_SHADER:                | SAMPLED
 *                    |     |                                  | SHADER_SAMPLED_READ             |
 * results copy dst   | W   | (buffer, specularCmdCopySolver-  | COPY: TRANSFER_WRITE            | TRANSFER_DST
 *                    |     |   Results only)                  |                                 |
 *
 * Synchronization at the boundary: before specularRecordFrame, the host makes
 * its writes visible to the first stage/access above (e.g. its colour writes
 * to COLOR_ATTACHMENT_OUTPUT read|write, its depth writes to FRAGMENT_SHADER
 * sampled reads, with the layout change that the table's entry layout needs;
 * the host's vertex-buffer writes, if it animates them on the GPU, to
 * COMPUTE_SHADER and VERTEX_SHADER storage reads). After it, the host
 * synchronizes its next use against the last stage/access above (colour:
 * COLOR_ATTACHMENT_OUTPUT writes). The module never changes the layout of a
 * host image and leaves every host image in the layout it received.
 * Everything else (solver results, compacted indices, the reflected-radiance
 * image, the module's depth-stencil, per-frame uniform data) is the module's
 * own, ringed per frame slot, and synchronized inside the recorded commands.
 *
 * Vertex data: see SpecularVertexStream and SpecularMeshDesc. Indices are
 * triangle lists, UINT32 or UINT16 (index data starts at a multiple of 4
 * bytes).
 *
 * Submission: the host submits the command buffers it recorded frames into in
 * the order it recorded them, on one queue of queueFamilyIndex (the module's
 * one-time initialisation, recorded into the first frame, is then done before
 * any later frame reads it).
 *
 * The reflector mask (where the reflection may be painted) comes from what
 * the host's opaque pass already produced; SpecularMaskSource picks which:
 *   - SPECULAR_MASK_SOURCE_DEPTH: the host's depth image. The module redraws
 *     the reflector and keeps its fragments whose linear view depth is within
 *     SpecularFrameDesc::maskDepthTolerance (relative) of the host's depth at
 *     that pixel: the host's hidden-surface removal decides, at the price of a
 *     band of at most a pixel or two where another surface touches the
 *     reflector within the tolerance. Every host has a depth buffer.
 *   - SPECULAR_MASK_SOURCE_ID_IMAGE: an R32_UINT image the host writes (an
 *     object-id or G-buffer target); the reflector's pixels hold its
 *     SpecularReflector::maskId. Exact, for hosts that have one.
 *
 * Frames in flight: the context is created with N frame slots. Each
 * specularRecordFrame names a slot in [0, N); the host guarantees that the GPU
 * has finished the last frame recorded with that slot (it waited on that
 * frame's fence), exactly as it does for its own per-frame resources. Per-slot
 * resources (results, compaction, images, descriptor sets, instance and light
 * data) are then rewritten; nothing another slot uses is touched. Objects the
 * host destroys (meshes, shapes) are released only after every slot has been
 * recorded once more, or at specularDestroyContext. Resizing: a frame whose
 * extent differs from the slot's last one recreates that slot's images; no call
 * is needed.
 */
#ifndef SPECULAR_REFLECTIONS_H_
#define SPECULAR_REFLECTIONS_H_

#if !defined(VULKAN_H_) && !defined(VULKAN_CORE_H_)
#include <vulkan/vulkan.h>
#endif

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ----------------------------------------------------------------- version */

#define SPECULAR_MAKE_VERSION(major, minor, patch) \
  ((((uint32_t)(major)) << 22) | (((uint32_t)(minor)) << 12) | ((uint32_t)(patch)))
#define SPECULAR_VERSION_MAJOR(version) ((uint32_t)(version) >> 22)
#define SPECULAR_VERSION_MINOR(version) (((uint32_t)(version) >> 12) & 0x3FFu)
#define SPECULAR_VERSION_PATCH(version) ((uint32_t)(version)&0xFFFu)

/* The version of this header. A library with the same major version and a
 * minor version at least this one accepts every struct of this header. */
#define SPECULAR_HEADER_VERSION SPECULAR_MAKE_VERSION(0, 4, 0)

/* The version of the library actually linked. Thread-safe. */
uint32_t specularGetVersion(void);

/* ------------------------------------------------------------------ results */

/* Every enum ends in a _MAX_ENUM of 0x7fffffff, as Vulkan's do: it is a
 * 32-bit int, and any value a host stores in it can be read and refused. */
typedef enum SpecularResult {
  SPECULAR_SUCCESS = 0,
  SPECULAR_ERROR_INVALID_ARGUMENT = -1,     /* a null, out-of-range or inconsistent input */
  SPECULAR_ERROR_UNSUPPORTED_DEVICE = -2,   /* the device lacks a requirement (the log says which) */
  SPECULAR_ERROR_UNSUPPORTED_FORMAT = -3,   /* a host format lacks a needed format feature */
  SPECULAR_ERROR_OUT_OF_HOST_MEMORY = -4,
  SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY = -5,
  SPECULAR_ERROR_VULKAN = -6,               /* another Vulkan call failed (the log names it) */
  SPECULAR_ERROR_STRUCT_VERSION = -7,       /* an unknown sType or a structSize too small */
  SPECULAR_ERROR_NOT_STAR_SHAPED = -8,      /* a mesh reflector is not star-shaped around O */
  SPECULAR_ERROR_NOT_IMPLEMENTED = -9,      /* a valid request this version does not do */
  SPECULAR_ERROR_INTERNAL = -10,
  SPECULAR_RESULT_MAX_ENUM = 0x7fffffff
} SpecularResult;

/* A static English name ("SPECULAR_ERROR_INVALID_ARGUMENT"). Thread-safe. */
const char* specularResultName(SpecularResult result);

/* ------------------------------------------------------------------ logging */

typedef enum SpecularLogLevel {
  SPECULAR_LOG_ERROR = 0,  /* the reason of a failed call */
  SPECULAR_LOG_WARNING = 1,
  SPECULAR_LOG_INFO = 2,
  SPECULAR_LOG_LEVEL_MAX_ENUM = 0x7fffffff
} SpecularLogLevel;

/* One line, no trailing newline, valid during the call only. Called on the
 * thread of the API call that logs. */
typedef void (*PFN_specularLog)(SpecularLogLevel level, const char* message, void* userData);

/* ---------------------------------------------------------- struct versions */

/* Every description struct starts with sType and structSize (sizeof the
 * struct as the host compiled it). Set both; a library rejects an unknown
 * sType or a structSize smaller than its first version of the struct with
 * SPECULAR_ERROR_STRUCT_VERSION, and reads only structSize bytes (fields added
 * later are zero, their default, for an older host). */
typedef enum SpecularStructType {
  SPECULAR_STRUCT_TYPE_REQUIREMENTS = 1,
  SPECULAR_STRUCT_TYPE_CONTEXT_DESC = 2,
  SPECULAR_STRUCT_TYPE_MESH_DESC = 3,
  SPECULAR_STRUCT_TYPE_REFLECTOR_SHAPE_DESC = 4,
  SPECULAR_STRUCT_TYPE_FRAME_DESC = 5,
  SPECULAR_STRUCT_TYPE_FRAME_STATS = 6,
  SPECULAR_STRUCT_TYPE_MAX_ENUM = 0x7fffffff
} SpecularStructType;

/* ------------------------------------------------------------------ handles */

typedef struct SpecularContext_T* SpecularContext;
typedef struct SpecularMesh_T* SpecularMesh;
typedef struct SpecularReflectorShape_T* SpecularReflectorShape;

/* ------------------------------------------------------------- requirements */

/* What the module needs, and whether a physical device has it. Everything the
 * module uses is Vulkan 1.3 core: no extension. */
typedef struct SpecularRequirements {
  SpecularStructType sType; /* SPECULAR_STRUCT_TYPE_REQUIREMENTS */
  uint32_t structSize;

  uint32_t apiVersion; /* out: the Vulkan version needed (VK_API_VERSION_1_3) */
  /* out: the features needed, by their Vulkan names, comma-separated (a static
   * string), e.g. "synchronization2, dynamicRendering, ...". */
  const char* featureNames;
  /* out: the format features needed, one "FORMAT: FEATURE" per entry,
   * semicolon-separated (a static string). */
  const char* formatFeatureNames;
  /* out: VK_TRUE when the physical device (and the formats below) have all of
   * it; otherwise `reason` names the first thing missing. */
  VkBool32 supported;
  char reason[256];

  /* in (optional, VK_FORMAT_UNDEFINED: not checked): the host's formats, so
   * their format features are checked too. */
  VkFormat colorFormat;     /* needs COLOR_ATTACHMENT_BLEND */
  VkFormat maskDepthFormat; /* mask source DEPTH: needs SAMPLED_IMAGE */
  VkFormat shadowMapFormat; /* needs SAMPLED_IMAGE and SAMPLED_IMAGE_DEPTH_COMPARISON */
} SpecularRequirements;

/* Fills `requirements` (sType and structSize set by the caller, in-fields
 * read) for `physicalDevice`. `getInstanceProcAddr` is the host's; the call
 * loads the few physical-device queries it needs through it. Valid before the
 * VkDevice exists. Thread-safe. Returns SPECULAR_SUCCESS whenever the query
 * ran, supported or not. */
SpecularResult specularQueryRequirements(VkInstance instance, VkPhysicalDevice physicalDevice,
                                         PFN_vkGetInstanceProcAddr getInstanceProcAddr,
                                         SpecularRequirements* requirements);

/* Sets to VK_TRUE, in the host's own feature structs, every feature the
 * module needs (it never clears one). Any pointer may be null when the host
 * does not chain that struct, provided the module needs nothing from it (the
 * call returns SPECULAR_ERROR_INVALID_ARGUMENT otherwise). Thread-safe. */
SpecularResult specularEnableRequiredFeatures(VkPhysicalDeviceFeatures* features10,
                                              VkPhysicalDeviceVulkan12Features* features12,
                                              VkPhysicalDeviceVulkan13Features* features13);

/* ------------------------------------------------------------------ context */

typedef enum SpecularMaskSource {
  SPECULAR_MASK_SOURCE_DEPTH = 0,    /* the host's depth image (see the table above) */
  SPECULAR_MASK_SOURCE_ID_IMAGE = 1, /* an R32_UINT image holding maskId on reflector pixels */
  SPECULAR_MASK_SOURCE_MAX_ENUM = 0x7fffffff
} SpecularMaskSource;

typedef enum SpecularSolver {
  SPECULAR_SOLVER_ROBUST = 0, /* damped Newton in the tangent plane (default) */
  SPECULAR_SOLVER_RH06 = 1,   /* the paper's triangle secant method */
  SPECULAR_SOLVER_MAX_ENUM = 0x7fffffff
} SpecularSolver;

/* What is drawn between the reflected vertices (added in version 0.3). */
typedef enum SpecularEdges {
  /* The default: a triangle whose reflection ends inside it (some vertices
   * beyond the reflector's contour seen from the eye or its clip plane, or
   * inside it) is cut where it ends, the new boundary points solved like
   * vertices; and an edge whose true reflection leaves the straight chord by
   * more than refinePixels at its midpoint is split there, recursively up to
   * refineLevels halvings. */
  SPECULAR_EDGES_CLIP_AND_REFINE = 0,
  /* (Both: a compute pass after the solve; the pieces are drawn from extra
   * vertex slots, three per source triangle plus 768 per instance, and what
   * does not fit is left out; the solves on edges use the robust solver.) */
  SPECULAR_EDGES_CLIP = 1,    /* cut, but every edge a straight chord */
  SPECULAR_EDGES_VERTICES = 2, /* the paper's: a triangle is drawn only when its three
                                  vertices reflect, with straight edges */
  SPECULAR_EDGES_MAX_ENUM = 0x7fffffff
} SpecularEdges;

typedef struct SpecularContextDesc {
  SpecularStructType sType; /* SPECULAR_STRUCT_TYPE_CONTEXT_DESC */
  uint32_t structSize;
  uint32_t headerVersion; /* SPECULAR_HEADER_VERSION */

  /* The host's Vulkan objects; the module never creates or destroys them. */
  VkInstance instance;
  VkPhysicalDevice physicalDevice;
  VkDevice device; /* created with the features specularQueryRequirements lists */
  uint32_t queueFamilyIndex; /* of the queue the host submits the recorded work on;
                                needs graphics and compute */
  PFN_vkGetInstanceProcAddr getInstanceProcAddr; /* required: every function is loaded through it */
  PFN_vkGetDeviceProcAddr getDeviceProcAddr;     /* required (see "Function loading") */
  /* Optional: passed to every vkCreate* / vkDestroy* / vkAllocateMemory /
   * vkFreeMemory the module makes on `device`; must outlive the context.
   * specularDestroyContext frees everything allocated through them. They
   * must be thread-safe: the first frame that needs a pipeline compiles it
   * on a thread of its own, beside the frame's other new pipelines. */
  const VkAllocationCallbacks* allocationCallbacks;
  /* Optional; used for every pipeline the module creates, from several
   * threads at once (so not one created EXTERNALLY_SYNCHRONIZED). */
  VkPipelineCache pipelineCache;

  uint32_t framesInFlight; /* N frame slots, 1 to 8 */
  VkFormat colorFormat;    /* the colour target's format (needs COLOR_ATTACHMENT_BLEND) */
  SpecularMaskSource maskSource;

  /* Solver settings (zero: the defaults). */
  SpecularSolver solver;
  uint32_t maxIterations; /* 1 to 1000; 0: 24 */
  float tolerancePixels;  /* stop when a step moves P less than this, in (0, 100]; 0: 0.25 */

  /* Device memory: the module allocates blocks of this many bytes (0: 64 MiB)
   * per memory type and sub-allocates its buffers and images from them
   * (honouring alignment and bufferImageGranularity); a resource larger than a
   * block gets one of its own, freed with it. Blocks are returned to the
   * device at specularDestroyContext. */
  VkDeviceSize memoryBlockSize;

  PFN_specularLog log; /* optional */
  void* logUserData;

  /* Fields added in version 0.2 (an older host's structSize ends before
   * them: they read as zero, their default). */

  /* The most bytes of device memory the module holds in all its blocks; 0: no
   * limit but the device's. A buffer or image that would exceed it fails with
   * SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY and a log line naming what it is and
   * its size (see "Errors"). */
  VkDeviceSize deviceMemoryBudget;

  /* Fields added in version 0.3 (zero for an older host: no own shadow pass,
   * the edge pass at its defaults). */

  /* The module's own shadow pass, for a host that has no shadow maps: when
   * not 0, every frame whose shadows.depthArrayView is null is lit with
   * shadow maps the module draws in that frame (recorded before its
   * reflection passes, into its own per-slot D32_SFLOAT array of
   * ownShadowMapSize x ownShadowMapSize texels a layer, 16 to 8192), from
   * every instance of the frame and every reflector that has none, all
   * two-sided occluders. Layers per light, fitted to ownShadowBounds: a
   * directional light one orthographic layer over the box; a spot light of
   * outer cone up to 60 degrees one perspective layer over its cone; a point
   * light or a wider spot six 90-degree cube faces. Filtering: 3x3-texel
   * PCF (4 bilinear compare taps), the receiver moved one texel along its
   * normal, depth bias 2 + 1.5 slope. A frame that gives shadow maps uses the
   * host's, as before. 0: off (unshadowed without host maps). D32_SFLOAT
   * then needs what SpecularRequirements::shadowMapFormat lists
   * (SPECULAR_ERROR_UNSUPPORTED_FORMAT otherwise). */
  uint32_t ownShadowMapSize;
  /* With ownShadowMapSize: the world box, min x, y, z then max x, y, z, that
   * holds every shadow caster and receiver of every frame (a level's
   * bounds); finite, min <= max. Outside it nothing is shadowed. */
  float ownShadowBounds[6];

  /* The edge pass (zero: its default). */
  SpecularEdges edges;
  uint32_t refineLevels; /* CLIP_AND_REFINE: halvings of an edge at most, 1 to 8; 0: 3 */
  float refinePixels;    /* CLIP_AND_REFINE: the chord's allowed miss, in (0, 100] pixels; 0: 0.5 */

  /* Work the module skips because a frame does not need it; each rule keeps
   * the image as it is. SPECULAR_SKIP_* bits set here turn rules off (0: every
   * rule on), for benchmarks that time a rule and tests that compare with and
   * without it. */
  uint32_t disabledSkipRules;

  /* Temporal reuse (zero: off), per frame slot: what a slot's last frame
   * solved is the starting point of the next frame recorded in that slot
   * (with one frame in flight, the previous frame). */

  /* VK_TRUE: each vertex's solve starts from its reflection point of the
   * slot's last frame when that is still valid: it converged there, the same
   * vertex numbering (instances and meshes) is drawn, and both the vertex and
   * the eye moved less than SPECULAR_WARM_START_MAX_MOTION of their distance
   * from the reflector's O (in the reflector's own space); otherwise from the
   * usual start, as is a warm-started solve that does not converge. Answers
   * agree with a cold start within tolerancePixels. The
   * robust solver only (SPECULAR_SOLVER_RH06 keeps its own start). */
  VkBool32 warmStart;
  /* VK_TRUE: a reflector whose inputs are those of the slot's last frame
   * (the same view and projection, extent, instances, meshes and their
   * objectToWorld, its own objectToWorld and shape) reuses that frame's
   * solution: no transform or solver dispatch is recorded for it. The module
   * cannot see the host rewrite a mesh's vertex buffers: a host that does
   * sets SpecularFrameDesc::verticesChanged for that frame. */
  VkBool32 reuseStaticSolutions;

  /* Fields added in version 0.4 (zero for an older host: one reflection per
   * vertex). */

  /* VK_TRUE: a mesh reflector seen from outside that is star-shaped but not
   * convex (a teapot's lid: dome, neck) shows a vertex's reflection in each of
   * its patches, not one in all. At specularCreateReflectorShape its
   * triangles are split into patches: each connected region where the surface
   * is convex (or flat), or curves inwards, of at least 8 triangles (up to
   * 8, the largest; the rest joins the largest). Each frame every patch
   * that may face the eye is solved on its own (the largest from the usual
   * start, the others from where the largest's answer lies on them or from
   * their point nearest to a mirror direction; an answer outside the patch is
   * no reflection), masked to its own pixels and composited, as if it were a
   * reflector of its own: the solve, edge pass and reflected-scene draw are
   * repeated per patch (on the built-in teapot about 2.3 times the frame). A
   * frame's SpecularReflector::mesh other than the shape's is one patch.
   * specularCmdCopySolverResults copies the largest patch's answers.
   * A concave sphere or ellipsoid (SpecularReflectorShapeDesc::concave: a bowl) shows a
   * vertex at two or more points; each frame every vertex gets a second
   * solve, started where the path length's derivative changes sign along the
   * great circle through the directions of the eye and the vertex (away from
   * the first answer), and no second reflection where it finds the first
   * again; the second image is drawn with the first into one depth buffer, so
   * the surface nearest along each reflected ray shows. There a saddle of the
   * path length is a reflection, not unstable (only a near-degenerate one,
   * near a caustic, is). The solve, edge pass and reflected-scene draw are
   * repeated for the second image; specularCmdCopySolverResults copies the
   * first's answers. */
  VkBool32 severalReflections;
} SpecularContextDesc;

typedef enum SpecularSkipRule {
  /* A reflector's own vertices are not solved (it is never drawn in itself). */
  SPECULAR_SKIP_REFLECTOR_OWN_VERTICES = 1u << 0,
  /* Instances whose bounding sphere cannot appear in a sphere reflector from
   * this eye (it lies where the sphere's cap seen from the eye and the cap
   * seen from the object do not meet) are neither solved nor drawn in it. */
  SPECULAR_SKIP_HIDDEN_INSTANCES = 1u << 1,
  /* Solver pipelines are compiled when a frame first needs their variant
   * (solver, reflector kind, mirror side), not all at context creation. */
  SPECULAR_SKIP_UNUSED_SOLVER_PIPELINES = 1u << 2,
  /* A vertex whose segment to the eye passes through a convex closed-form
   * reflector (sphere, ellipsoid; not a mesh, which may be non-convex), in
   * the eye's shadow behind it, ends no_reflection before the first solver
   * iteration instead of after several: only where the solver's own
   * visibility test would fail at every point of the mirror, so no status
   * changes (with the rule its iterations read 0). */
  SPECULAR_SKIP_NO_REFLECTION_EARLY = 1u << 3,
  /* The reflector's passes (back faces, reflected scene, composite) render
   * only the rectangle of the target that holds the reflector (its mesh's
   * bounds, SpecularMeshDesc::boundsCenter and boundsRadius, projected;
   * without them an analytic shape's bounds grown by 2%, a mesh shape's
   * own), and a reflected triangle
   * that covers no pixel centre of it (its reflection beside the rectangle or
   * off screen, degenerate, or smaller than a pixel between centres) is not
   * drawn; on a sphere mirror seen from outside, an instance whose bounding
   * sphere's reflections can all be proved to land outside the rectangle is
   * neither solved nor drawn in it. The reflector's mesh must lie inside
   * those bounds. */
  SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT = 1u << 5,
  /* On a sphere mirror seen from outside, an instance whose bounding sphere
   * lies wholly beyond the distance from the mirror's centre O where an
   * environment map from O shows it within a pixel of its exact reflection
   * (the distance follows from that pixel error: f R^2 / (4 (|EO| - R)) for
   * f pixels per radian of eye rays and mirror radius R) is not solved: it
   * is drawn, with the reflected scene's shading seen from O, into the
   * module's own cube map from O (faces of 2 f / (1 + (|EO| - R) / R)
   * texels, 16 to 1024), which shows on the mirror's pixels where no exact
   * reflection lies. The map is kept per frame slot and drawn again only when
   * a distant instance, O, the lights or the host's shadow matrices changed
   * (or verticesChanged is set); shadows that nearer moving objects cast on
   * the distant ones are not followed. */
  SPECULAR_SKIP_DISTANT_BY_ENVMAP = 1u << 6,
  /* With severalReflections, each patch of a split mesh reflector but the
   * largest is solved and drawn only for the instances it can show: the
   * patch is cut into pieces, each bounded by a sphere holding its points and
   * a cone holding its normals (the mesh's area-weighted vertex normals and
   * facet normals, 3 degrees to spare: the mesh's own normals must lie that
   * close to them), and an instance whose bounding sphere
   * (SpecularMeshDesc::boundsCenter and boundsRadius; one without is kept)
   * lies outside every piece's cone of mirror directions from the eye is
   * neither solved nor drawn in that patch. A patch none of whose pieces can
   * face the eye is not solved at all. */
  SPECULAR_SKIP_PATCH_UNREACHABLE = 1u << 7,
  SPECULAR_SKIP_RULE_MAX_ENUM = 0x7fffffff
} SpecularSkipRule;

/* Warm start's bound on motion between a slot's frames, as a fraction of the
 * distance from the reflector's O (about 3 degrees as seen from O). */
#define SPECULAR_WARM_START_MAX_MOTION 0.05f

/* Creates the module's context on the host's device: loads every Vulkan
 * function it calls through getInstanceProcAddr (see "Function loading"),
 * checks the requirements (SPECULAR_ERROR_UNSUPPORTED_DEVICE / _FORMAT
 * otherwise), and creates its pipelines. Records and submits nothing.
 * Device memory: a few blocks of memoryBlockSize per memory type, with
 * allocationCallbacks, within deviceMemoryBudget (see SpecularContextDesc);
 * SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY when the budget (or the device) cannot
 * hold the context's own stand-in images.
 *
 * Function loading: the library links no Vulkan library and calls no
 * exported vk* symbol. Every function, device-level ones included, is loaded
 * through getInstanceProcAddr(instance, name); the entry points it returns
 * for device-level commands dispatch on their VkDevice / VkCommandBuffer /
 * VkQueue (Vulkan requires this of vkGetInstanceProcAddr), so one set works
 * for every device. getDeviceProcAddr must be set but is not called by this
 * version. The loaded functions are one process-wide set per copy of the
 * library, replaced by each specularCreateContext, hence two rules for a
 * process with several contexts (several devices or instances): all must be
 * given getInstanceProcAddr functions whose entry points serve all of them
 * (the Vulkan loader's do, with or without layers; one driver's own
 * getInstanceProcAddr for one instance and another's for a second is not
 * supported), and specularCreateContext must not run while another thread is
 * inside a call of this library. A function the host's getInstanceProcAddr
 * does not give fails with SPECULAR_ERROR_INVALID_ARGUMENT naming it.
 * Every pipeline the module creates goes through pipelineCache when set. */
SpecularResult specularCreateContext(const SpecularContextDesc* desc, SpecularContext* context);

/* Destroys the context and everything still alive that was created from it.
 * The host must first make sure the GPU finished every frame recorded with it
 * (vkDeviceWaitIdle, or the fences of all its frame slots). Null is a no-op. */
void specularDestroyContext(SpecularContext context);

/* -------------------------------------------------------------------- meshes */

/* One vertex attribute stream: vertex v's attribute is read as 32-bit floats
 * at byte `offset + v * stride` of `buffer` (STORAGE_BUFFER usage), so offset
 * and stride must be multiples of 4. */
typedef struct SpecularVertexStream {
  VkBuffer buffer;     /* null: the stream is absent (uvs only) */
  VkDeviceSize offset;
  uint32_t stride;
  VkFormat format;
} SpecularVertexStream;

/* A host mesh by reference: the module reads the buffers every frame and never
 * copies them, so the host may rewrite vertex data (skinning, animation)
 * between frames, synchronizing as the table says. The buffers must outlive
 * the mesh (until the release described in "Frames in flight"). Positions,
 * normals and uvs may live in one interleaved buffer or in separate streams.
 * Index values are used as they are (no vertexOffset is added): the mesh's
 * vertices are v in [firstVertex, firstVertex + vertexCount), and every index
 * must lie there (0 for a mesh alone in its buffers). */
typedef struct SpecularMeshDesc {
  SpecularStructType sType; /* SPECULAR_STRUCT_TYPE_MESH_DESC */
  uint32_t structSize;

  uint32_t firstVertex;
  uint32_t vertexCount;
  SpecularVertexStream positions; /* object space; R32G32B32_SFLOAT or R32G32B32A32_SFLOAT
                                     (xyz read) */
  SpecularVertexStream normals;   /* object space, any length; the same formats */
  SpecularVertexStream uvs;       /* R32G32_SFLOAT; absent: no base colour image */

  VkBuffer indexBuffer;     /* STORAGE_BUFFER usage */
  VkDeviceSize indexOffset; /* byte offset of index 0 (a multiple of 4) */
  VkIndexType indexType;    /* VK_INDEX_TYPE_UINT32 or VK_INDEX_TYPE_UINT16 */
  uint32_t indexCount;      /* a multiple of 3 (triangle list, counter-clockwise front) */

  /* VK_TRUE when the mesh is closed (watertight): as a reflector it then
   * hides its own far side (the back-face depth test). */
  VkBool32 closed;

  /* Optional (added after 0.2.0; zero from an older host): a sphere holding
   * every vertex, object space, for the skipping rules (SpecularSkipRule). A
   * radius that is 0, negative or not finite: unknown, never skipped. */
  float boundsCenter[3];
  float boundsRadius;
} SpecularMeshDesc;

SpecularResult specularCreateMesh(SpecularContext context, const SpecularMeshDesc* desc,
                                  SpecularMesh* mesh);
/* Released once no frame in flight can use it (see "Frames in flight"). */
void specularDestroyMesh(SpecularContext context, SpecularMesh mesh);

/* --------------------------------------------------------- reflector shapes */

typedef enum SpecularReflectorKind {
  SPECULAR_REFLECTOR_SPHERE = 0,    /* closed form: centre, radius */
  SPECULAR_REFLECTOR_ELLIPSOID = 1, /* closed form: centre, axes, radii */
  SPECULAR_REFLECTOR_MESH = 2,      /* a star-shaped mesh: the cube map of r(d) around origin */
  SPECULAR_REFLECTOR_KIND_MAX_ENUM = 0x7fffffff
} SpecularReflectorKind;

/* A reflector's shape in its own (object) space; it moves with the
 * reflector's objectToWorld each frame at no cost. */
typedef struct SpecularReflectorShapeDesc {
  SpecularStructType sType; /* SPECULAR_STRUCT_TYPE_REFLECTOR_SHAPE_DESC */
  uint32_t structSize;

  SpecularReflectorKind kind;
  float center[3];  /* SPHERE, ELLIPSOID: object space */
  float radii[3];   /* SPHERE: radii[0]; ELLIPSOID: along the three axes */
  float axes[9];    /* ELLIPSOID: orthonormal axes, column-major 3x3; all zero: identity */
  /* O, the centre of the star-shaped parameterisation, object space. SPHERE:
   * ignored (the centre). ELLIPSOID and MESH: any point from which the whole
   * surface is visible (for a convex surface, any inside point). */
  float origin[3];
  VkBool32 concave; /* VK_TRUE: the inner face reflects (a bowl seen from inside) */

  /* MESH only. */
  SpecularMesh mesh;        /* the reflector's geometry */
  uint32_t cubeFaceSize;    /* texels per cube-map face edge; 0: 256 */
  /* The mesh's data on the CPU, read during this call only: the cube map of
   * r(d) itself is built on the GPU from the mesh's buffers, but the CPU copy
   * is checked for star-shapedness around `origin` (384 rays: a mesh that
   * fails gets SPECULAR_ERROR_NOT_STAR_SHAPED; one that fails only between
   * those rays is not detected) and binned into the build's tiles. Tightly
   * packed float3 positions (the mesh's vertexCount, object space) and uint32
   * indices (its indexCount, relative to firstVertex: in [0, vertexCount));
   * cpuNormals is not read. */
  const float* cpuPositions;
  const float* cpuNormals;
  const uint32_t* cpuIndices;
  /* MESH only: the cube map's build is recorded here (a compute dispatch
   * reading the mesh's buffers, then a layout transition); the host submits
   * it before, or in, the command buffer of its next specularRecordFrame, on
   * the same queue, with the mesh's buffers already written. */
  VkCommandBuffer uploadCommandBuffer;

  /* SPHERE, ELLIPSOID (added in 0.2: a host that sets a smaller
   * structSize gets zero here): an open reflector, a mesh covering only part
   * of the surface (a bowl), is the part n . (P - origin) <= clipPlane[3] of
   * it, n = (clipPlane[0], [1], [2]) a unit vector in object space (origin: the
   * centre for a SPHERE); a vertex whose reflection lies only beyond the plane
   * has none. All zero: the whole closed surface. MESH: ignored. */
  float clipPlane[4];
} SpecularReflectorShapeDesc;

SpecularResult specularCreateReflectorShape(SpecularContext context,
                                            const SpecularReflectorShapeDesc* desc,
                                            SpecularReflectorShape* shape);
/* Released once no frame in flight can use it (see "Frames in flight"). */
void specularDestroyReflectorShape(SpecularContext context, SpecularReflectorShape shape);

/* -------------------------------------------------------------------- frames */

/* glTF metallic-roughness factors. The base colour image, when given, is
 * multiplied in (sRGB decoding is the view's format's business). */
typedef struct SpecularMaterial {
  float baseColor[4]; /* linear rgb, a unused */
  float emissive[3];  /* emitted radiance, linear */
  float metallic;
  float roughness;
  VkImageView baseColorView; /* optional (needs uv): SAMPLED, SHADER_READ_ONLY_OPTIMAL */
  VkSampler baseColorSampler; /* with baseColorView */
} SpecularMaterial;

/* One object drawn this frame: reflected in every reflector (except in
 * itself, see SpecularReflector::instance). */
typedef struct SpecularInstance {
  SpecularMesh mesh;
  float objectToWorld[16];
  SpecularMaterial material;
} SpecularInstance;

typedef struct SpecularReflector {
  SpecularReflectorShape shape;
  SpecularMesh mesh;        /* drawn for the mask, back faces and composite */
  float objectToWorld[16];  /* a similarity (see Conventions) */
  SpecularMaterial material; /* base colour and metallic give mirrorReflectance */
  /* The index, in this frame's instance list, of the reflector's own
   * instance (not reflected in itself), or UINT32_MAX when it has none. */
  uint32_t instance;
  uint32_t maskId; /* mask source ID_IMAGE: the value of its pixels */
} SpecularReflector;

/* KHR_lights_punctual, the layout of shared/shading.h's LightData (four vec4). */
#define SPECULAR_LIGHT_POINT 0
#define SPECULAR_LIGHT_DIRECTIONAL 1
#define SPECULAR_LIGHT_SPOT 2
typedef struct SpecularLight {
  float position[3]; /* world (point, spot) */
  float type;        /* SPECULAR_LIGHT_*, as a float */
  float direction[3]; /* unit, the direction the light travels (directional, spot) */
  float range;        /* 0: infinite */
  float color[3];     /* linear */
  float intensity;    /* candela (point, spot), lux (directional) */
  float cosOuterCone;
  float cosInnerCone;
  float unused[2];
} SpecularLight;

/* Which layers of the host's shadow-map array belong to a light, and how to
 * filter them (the layout of shared/render_types.h's LightShadow). */
typedef struct SpecularLightShadow {
  uint32_t firstLayer;
  uint32_t layerCount;   /* 0: unshadowed; 1: one map; 6: cube faces +X,-X,+Y,-Y,+Z,-Z
                            around the light position; 2 to 4 with perspective 0: nested
                            orthographic maps, finest first (a point uses the first whose
                            area holds its filter taps; texelSize is the first's) */
  uint32_t filterRadius; /* PCF: 2r x 2r bilinear compare taps, one texel apart (0: one tap) */
  uint32_t perspective;  /* 1: perspective layers (point, spot), 0: orthographic */
  float texelSize;       /* world size of a texel (per unit distance when perspective) */
  float normalOffsetTexels; /* the receiver is moved along its normal by this many texels */
  float unused[2];
} SpecularLightShadow;

/* Shadow maps the host already drew (or none: then the module's own, when
 * SpecularContextDesc::ownShadowMapSize is set, or no shadows). Layer l is sampled at
 * layerMatrices[l] * worldPosition (a world -> Vulkan clip matrix; depth 0
 * near, stored depth compared LESS_OR_EQUAL with the receiver's: lit when the
 * receiver's depth <= the stored one), with a linear-filtered comparison
 * sampler the module owns (clamp to edge). Points outside a layer's frustum
 * are lit. */
typedef struct SpecularShadowMaps {
  VkImageView depthArrayView; /* VK_IMAGE_VIEW_TYPE_2D_ARRAY of a depth format; null: no shadows */
  VkImageLayout layout;       /* SHADER_READ_ONLY_OPTIMAL or DEPTH_(STENCIL_)READ_ONLY_OPTIMAL */
  uint32_t layerCount;
  const float* layerMatrices; /* 16 floats per layer */
  const SpecularLightShadow* lightShadows; /* one per light (lightCount) */
} SpecularShadowMaps;

typedef void (*PFN_specularPassRecorded)(void* userData, const char* pass, VkCommandBuffer commandBuffer);

typedef struct SpecularFrameDesc {
  SpecularStructType sType; /* SPECULAR_STRUCT_TYPE_FRAME_DESC */
  uint32_t structSize;

  uint32_t frameSlot; /* [0, framesInFlight); the slot's last frame has completed */

  float view[16];       /* world -> view */
  float projection[16]; /* view -> Vulkan clip */
  VkExtent2D extent;    /* of the colour and mask images */

  /* The host's colour target: the reflection is added to it (blend ONE, ONE). */
  VkImage colorImage;
  VkImageView colorView;
  /* The mask source named at creation: the host's depth (a depth-aspect view)
   * or the R32_UINT id image. */
  VkImageView maskView;
  VkImageLayout maskLayout;
  float maskDepthTolerance; /* DEPTH: relative linear-depth tolerance; 0: 1e-4 */

  const SpecularInstance* instances;
  uint32_t instanceCount;
  const SpecularReflector* reflectors;
  uint32_t reflectorCount;
  const SpecularLight* lights;
  uint32_t lightCount;
  SpecularShadowMaps shadows;

  /* Optional GPU timing: when timestampPool is not null, the module writes
   * SPECULAR_TIMESTAMP_COUNT timestamps at firstTimestamp.. (the host resets
   * them first and reads them after the frame): start, solve done,
   * compaction done, end. */
  VkQueryPool timestampPool;
  uint32_t firstTimestamp;

  /* Optional (added in 0.3; zero from an older host): called after each
   * of the module's passes is recorded, with the pass's name ("solve",
   * "compact", then per reflector on screen "back faces", "reflected scene",
   * "composite") and the frame's commandBuffer. A benchmarking host may end,
   * submit and wait for commandBuffer there and begin it again (from a pool
   * that allows the reset), so that the wall time of each waited submission
   * bounds one pass, on drivers whose timestamps inside one submission cannot
   * (lavapipe runs compute on the submitting thread and takes its timestamps
   * in the rasterizer's queue). Null: not called. */
  PFN_specularPassRecorded passRecorded;
  void* passRecordedUserData;
  /* Optional (added in 0.3; zero from an older host). VK_TRUE: the host rewrote
   * some mesh's vertex data since the slot's last frame (skinning, GPU
   * animation), so reuseStaticSolutions must solve again. */
  VkBool32 verticesChanged;
} SpecularFrameDesc;

#define SPECULAR_TIMESTAMP_COUNT 4u

/* What one recorded frame did (CPU-side, known at record time). */
typedef struct SpecularFrameStats {
  SpecularStructType sType; /* SPECULAR_STRUCT_TYPE_FRAME_STATS */
  uint32_t structSize;
  uint32_t reflectorsOnScreen; /* reflectors whose bounds met the view, solved and drawn */
  uint32_t solvedVertices;     /* world vertices solved, summed over all reflectors
                                * (each patch of a split one and each second image
                                * of a concave one counted again) */

  /* Fields added in version 0.2 (written only when structSize holds them):
   * the context's device memory after this frame. */
  uint32_t memoryAllocateCalls; /* vkAllocateMemory calls since specularCreateContext */
  uint32_t memoryBlocks;        /* device-memory blocks held now */
  VkDeviceSize memoryBlockBytes; /* bytes in those blocks */
  VkDeviceSize memoryUsedBytes;  /* bytes of them sub-allocated to live buffers and images */

  /* Added in version 0.3 (written only when structSize holds them): of the
   * reflectors on screen, how many were solved (a solver dispatch recorded),
   * how many reused the slot's last solution (reuseStaticSolutions), and how
   * many solves were warm started (warmStart; per vertex, where still valid). */
  uint32_t solvedReflectors;
  uint32_t reusedReflectors;
  uint32_t warmStartedReflectors;
} SpecularFrameStats;

/* Records the whole method for one frame into `commandBuffer` (outside any
 * render pass / dynamic rendering): per reflector on screen, the transform of
 * every instance's vertices into the reflector's space, the solve, the
 * triangle compaction (with the edge pass, SpecularEdges), the back-face
 * depth, the mask, the reflected scene lit by `lights` with `shadows`, and the
 * composite onto the colour target.
 * Submits and waits for nothing. `stats` is optional. Work a frame does not
 * need is skipped (SpecularSkipRule, each rule a switch of the context). The
 * first frame that needs a pipeline (a solver variant for a reflector kind,
 * the edge pass's) compiles it, all such pipelines at once on threads of
 * their own, and returns when they are made. */
SpecularResult specularRecordFrame(SpecularContext context, VkCommandBuffer commandBuffer,
                                   const SpecularFrameDesc* frame, SpecularFrameStats* stats);

/* One solver result per world vertex (32 bytes, shared/solver_types.h's
 * SolverResult: P in world space and |PV|, iterations, status), the vertices
 * numbered instance after instance in the last frame's order, each instance's
 * vertices in mesh order. Records a copy of reflector `reflectorIndex`'s
 * results of the slot's last recorded frame into `dst` at `dstOffset`; call
 * it right after specularRecordFrame, in the same command buffer. The copy
 * is 32 bytes times the frame's world-vertex count, and nothing when
 * that reflector was off screen (`bytesWritten` 0). Vertices a skipping rule
 * left unsolved (SpecularSkipRule: the reflector's own, an instance it cannot
 * show or shows only off its screen rectangle) read as no reflection: every 32-bit word of their result is
 * SPEC_SOLVER_NO_REFLECTION (2). For tests and tools. */
SpecularResult specularCmdCopySolverResults(SpecularContext context, VkCommandBuffer commandBuffer,
                                            uint32_t frameSlot, uint32_t reflectorIndex,
                                            VkBuffer dst, VkDeviceSize dstOffset,
                                            VkDeviceSize* bytesWritten);

/* What the edge pass (SpecularEdges) did for one reflector in a frame
 * (added in version 0.3), over all instances. */
typedef struct SpecularEdgeStats {
  uint32_t trianglesListed;  /* straddling the end of the reflection, or with a reflected
                                edge long enough to be tested for refinement */
  uint32_t trianglesRefined; /* of those, with an edge split */
  uint32_t trianglesClipped; /* of those, cut where their reflection ends */
  uint32_t extraTriangles;   /* the pieces drawn for the listed triangles */
} SpecularEdgeStats;

/* Records a copy of reflector `reflectorIndex`'s SpecularEdgeStats of the
 * slot's last recorded frame (16 bytes, written on the GPU) into `dst` at
 * `dstOffset`, as specularCmdCopySolverResults does; nothing when that
 * reflector was off screen or the edges are SPECULAR_EDGES_VERTICES
 * (`bytesWritten` 0). For tests and tools. */
SpecularResult specularCmdCopyEdgeStats(SpecularContext context, VkCommandBuffer commandBuffer,
                                        uint32_t frameSlot, uint32_t reflectorIndex, VkBuffer dst,
                                        VkDeviceSize dstOffset, VkDeviceSize* bytesWritten);

#ifdef __cplusplus
}
#endif

#endif /* SPECULAR_REFLECTIONS_H_ */
