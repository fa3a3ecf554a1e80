#pragma once
// Small geometry operations on meshes shared by the procedural generators and
// the glTF loader.
#include "engine/scene/scene.h"

namespace spec::scene {

// Area-weighted vertex normals from the triangles (the un-normalised cross
// product of two edges is twice the area, so summing it weights by area).
// Vertices that no triangle with area touches get +Y.
void computeVertexNormals(Mesh& mesh);

// Merges vertices whose positions lie within `tolerance` of each other: the
// merged vertex averages their normals (renormalised) and keeps the first UV.
// Triangles that collapse (two equal indices) are dropped.
void weldVertices(Mesh& mesh, float tolerance);

// Object-space bounds of the vertices; lo > hi when the mesh is empty.
void meshBounds(const Mesh& mesh, glm::vec3& lo, glm::vec3& hi);

}  // namespace spec::scene
