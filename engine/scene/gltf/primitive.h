#pragma once
// One glTF mesh primitive to a validated triangle-list Mesh. Internal to the
// glTF loader.
#include <string>

#include <tiny_gltf.h>

#include "engine/scene/gltf/accessor.h"
#include "engine/scene/scene.h"

namespace spec::scene::gltf {

// `where` names the primitive in errors ("mesh 2 \"Cup\" primitive 0").
// Throws spec::Error("<path>: <where>: <problem>") for an unsupported mode, a
// missing or ill-typed attribute, non-finite values or out-of-range indices.
Mesh convertPrimitive(const tinygltf::Primitive& primitive, AccessorReader& reader,
                      const std::string& path, const std::string& where);

}  // namespace spec::scene::gltf
