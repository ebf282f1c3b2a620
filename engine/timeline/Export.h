#pragma once
// Exporting a clip or a whole rendered timeline for artists: BVH and glTF 2.0 (.glb).
//
// Both first prepare the motion (prepareForExport): resample to `fps` (motion::resample), foot-skate
// cleanup (FootPlanter.h: every ankle contact run is held at its first frame's position, legs solved by
// two-bone IK, eased out over 4 frames), then "in place" (rootMotion = false: the root's X and Z are held
// at frame 0's for every frame; the height still moves).
//
// BVH (exportBvh): our skeleton, written by motion::writeBvh (atomic). Channels: the root has 6,
// "Xposition Yposition Zposition" then its three rotations; every other joint 3 rotations; the rotation
// channels of each joint follow its Joint::rotationOrder (ZXY for our model skeleton: "Zrotation
// Xrotation Yrotation", R = Rz * Rx * Ry), degrees. Frame Time = 1 / fps. Units: cm (default) or m
// (every offset, end site and root position times 0.01).
//
// glTF (exportGlb): character::writeGlb with one animation (rotation channels on every joint, a
// translation channel on the root, LINEAR) on the character's own joints:
//   rig == nullptr: the mesh has the motion's own joints (our default mannequin built on our skeleton),
//                   and the motion is written as it is;
//   rig != nullptr: a user character driven through the rig; its joints' per-frame world transforms are
//                   baked into local rotations + a root track (CharacterBake.h).
// Units: m (default, glTF's unit: metresPerUnit 0.01) or cm (metresPerUnit 1).
// Errors: momask::Error naming the output file (writeGlb/writeBvh), or saying why the cleanup is impossible.
#include <filesystem>
#include <optional>

#include "engine/character/CharacterRig.h"
#include "engine/character/SkinnedMesh.h"
#include "engine/motion/Motion.h"

namespace momask::timeline {

enum class LengthUnit { Centimetres, Metres };

struct ExportOptions {
    std::optional<float> fps;               // resample to this frame rate; none: keep the motion's
    std::optional<LengthUnit> units;        // none: BVH centimetres, glTF metres
    bool rootMotion = true;                 // false: in place (root XZ held at frame 0)
    bool footSkateCleanup = false;          // plant feet where contacts say so
};

// The motion as it will be written (still in cm): resampled, cleaned, in place as asked.
motion::Motion prepareForExport(const motion::Motion& motion, const ExportOptions& options);
// A copy with every length (offsets, end sites, root track) multiplied by `factor`.
motion::Motion scaleLengths(const motion::Motion& motion, float factor);

void exportBvh(const motion::Motion& motion, const std::filesystem::path& file, const ExportOptions& options = {});
void exportGlb(const character::SkinnedMesh& mesh, const character::CharacterRig* rig, const motion::Motion& motion,
               const std::filesystem::path& file, const ExportOptions& options = {});

}  // namespace momask::timeline
