#pragma once
// BVH reading and writing.
//
// Reader: any per-joint channel order; 6 channels (3 positions + 3 rotations, interleaved in any
// order) or 3 rotation channels per joint; End Sites; LF, CRLF or lone-CR line ends; a UTF-8 byte
// order mark; any whitespace. Values are in the file's units (cm for the Bandai Namco data) and
// degrees. Each joint's rotation channel order becomes its Joint::rotationOrder (channels
// "Zrotation Xrotation Yrotation" -> "ZXY", meaning R = Rz * Rx * Ry), so writing reproduces it.
//   Positions: the root's position channels replace its OFFSET and give rootPosition (a root with
//   3 channels stays at its OFFSET). Position channels of a non-root joint must be constant (within
//   1e-3) and replace its OFFSET (as in the Bandai Namco data, where they equal the OFFSET).
//   Carrier root: a BVH root with exactly one child that has position channels (Bandai's
//   `joint_Root` -> `Hips`) is folded into that child, which becomes the root (keeping its name,
//   rotation order and End Site), with
//     rootPosition = P_carrier + R_carrier * P_child,  R_root = R_carrier * R_child,
//   where P are the position channels (or the OFFSET without them); its skeleton offset is the sum
//   of the two OFFSETs. Any other animated non-root position is an error.
//   fps = 1 / Frame Time, rounded to a whole number when within 0.01 % of one (0.0333333 -> 30).
// Errors are momask::Error "FILE:LINE: what was expected": empty file, missing HIERARCHY/MOTION,
// truncated hierarchy or End Site, bad channel count or name, non-numeric or non-finite values,
// Frame Time <= 0, rows with too few/many values, fewer/more rows than `Frames:` declares. Memory
// is never reserved from the declared frame count alone. Speed: 500 frames x 22 joints x 6 channels
// in ~2 ms; all 3,076 Bandai Namco files (417k frames, 536 MB) in ~3 s of CPU time.
//
// Writer: our skeleton, 6 channels on the root (Xposition Yposition Zposition + rotations),
// 3 rotation channels elsewhere, each joint in its Joint::rotationOrder, degrees with 6 decimals
// (Euler angles unwrapped to be continuous across frames), tab-indented Blender-style layout.
// Joints are written depth-first (children in index order): re-reading the output gives the same
// skeleton and motion (joint positions within 1e-3 cm) for any skeleton stored depth-first, which
// every skeleton read from BVH is; others come back reordered depth-first.
#include <filesystem>
#include <string>

#include "engine/motion/Motion.h"

namespace momask::motion {

// `sourceName` is used in error messages (a path, or e.g. "<memory>").
Motion parseBvh(const std::string& text, const std::string& sourceName = "<memory>");
Motion readBvh(const std::filesystem::path& path);

std::string formatBvh(const Motion& motion);
// Atomic: writes PATH.tmp then renames over PATH. Throws momask::Error naming PATH on failure.
void writeBvh(const Motion& motion, const std::filesystem::path& path);

}  // namespace momask::motion
