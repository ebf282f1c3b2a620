#pragma once
// glTF 2.0 import (.glb or .gltf with its buffers) of a skinned character into a SkinnedMesh.
//
// What is read: the first skin; every node that uses it with a mesh, all triangle primitives of
// those meshes merged (points, lines, strips and fans are skipped); POSITION, JOINTS_0 (unsigned
// byte or short) and WEIGHTS_0 (float or normalised unsigned byte/short; renormalised to sum 1,
// a vertex with all-zero weights goes wholly to its first joint) are required; NORMAL is computed
// (area-weighted) where absent; colours are COLOR_0 times the material's baseColorFactor, or the
// factor alone, or none when no primitive has either; JOINTS_1/WEIGHTS_1, textures, morph targets
// and animations are ignored (images are never decoded).
//
// Joints: the skin's joints reordered parents-first (roots in skin order, then depth-first);
// a joint's parent is its nearest ancestor node that is also a skin joint, -1 where there is none
// (several roots are kept as several -1 joints); JOINTS_0 is remapped to the new order. A joint
// node without a name is "jointK" (K its skin index); a name already taken by an earlier joint gets
// "_N", the first N from its new index up that no joint's name uses. Hierarchies of any depth are
// read without recursion.
// restLocal = the joint node's transform relative to its parent joint (TRS or matrix, including
// any non-joint nodes in between); a root's restLocal is its full world transform (so a Z-up
// parent node such as COLLADA2GLTF's "Z_UP" is folded into it).
//
// Space: the mesh's vertices are moved into the world space of the rest pose by the bind transform
// B = restWorld[k] * inverseBindMatrices[k] of the most-weighted joint k (positions = B * v,
// inverseBind[j] = inverseBindMatrices[j] * B^-1, identity matrices when the file has none), which
// leaves every skinned pose unchanged and makes `positions` the bind-pose world positions when the
// file's rest pose is its bind pose.
//
// Units: glTF lengths are metres by the spec; SkinnedMesh is centimetres. Every length (positions,
// translations of restLocal and inverseBind) is multiplied by `centimetresPerUnit` (default 100).
// Files written by writeGlb with its defaults round-trip. Files authored in other units (Fox.glb of
// the Khronos samples is in centimetre-like units) need centimetresPerUnit = 1.
//
// Errors: momask::Error starting with the file name, saying what is wrong (unreadable file, not
// glTF, no skin, no mesh using the skin, a missing attribute, an accessor out of its buffer, a
// joint index out of range); bad input never crashes. Every offset, length and count is checked
// against the bytes behind it before anything is allocated (with checked arithmetic); an accessor
// without a bufferView (zeros, or sparse) may hold at most 2^24 components, and the skinned mesh at
// most 2^24 vertices and 2^26 triangle corners (primitives can share accessors, so their sum is
// checked before any vertex is read). Running out of memory is a momask::Error too.
#include <filesystem>

#include "engine/character/SkinnedMesh.h"

namespace momask::character {

struct GltfReadOptions {
    float centimetresPerUnit = 100.0f;   // the file's length unit in cm (glTF: metres)
};

SkinnedMesh readGltf(const std::filesystem::path& file, const GltfReadOptions& options = {});

}  // namespace momask::character
