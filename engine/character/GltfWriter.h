#pragma once
// glTF 2.0 binary (.glb) export of a skinned mesh, optionally with one animation.
//
// Layout: one scene whose roots are the root joint(s) and one mesh node (a sibling of the root
// joint, carrying the mesh and the skin); joint nodes keep the mesh's joint order and names, with
// TRS from restLocal; one primitive with POSITION (min/max), NORMAL, COLOR_0 (when the mesh has
// colours), JOINTS_0 (unsigned short; slots with weight 0 get joint 0), WEIGHTS_0 (float, sums 1),
// UNSIGNED_INT indices and one PBR material (white base colour times COLOR_0, metallic 0).
//
// Units: the mesh is in centimetres; every length (positions, joint translations, the translation
// part of the inverse bind matrices, the root track) is multiplied by `metresPerUnit`, so the default
// writes metres as the glTF spec asks. readGltf(file) with its default options reads it back in cm.
//
// Animation: a motion::Motion on the same joints (matched by name, each joint on both sides): per
// joint a rotation channel (the motion's local rotations as unit quaternions, xyzw, LINEAR,
// times = frame / fps), and a translation channel on the motion's root joint (its root track).
// Joint translations of the other joints stay the mesh's rest offsets.
#include <filesystem>
#include <optional>
#include <string>

#include "engine/character/SkinnedMesh.h"
#include "engine/motion/Motion.h"

namespace momask::character {

struct GlbOptions {
    float metresPerUnit = 0.01f;        // scale of every length on output (1 keeps centimetres)
    bool rootMotion = true;             // false: the root's X and Z are held at frame 0's (Y still moves)
    std::string animationName = "motion";
};

// Validates the mesh, then writes `out` atomically (a temporary file renamed over it).
// momask::Error naming the file on an invalid mesh, an animation whose joints do not match the mesh
// (naming the joint), an empty animation, or a write failure.
void writeGlb(const SkinnedMesh& mesh, const std::filesystem::path& out,
              const std::optional<motion::Motion>& animation = std::nullopt, const GlbOptions& options = {});

}  // namespace momask::character
