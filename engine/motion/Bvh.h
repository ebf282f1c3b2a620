#pragma once
// BVH reading and writing.
//
// Reader: any per-joint channel order, 3 or 6 channels per joint, End Sites, CRLF/LF, any
// whitespace. Position channels of a non-root joint replace its OFFSET (constant within 1e-3,
// as in the Bandai Namco data). A BVH root that is only a carrier — it has exactly one child
// and that child has animated position channels (Bandai's `joint_Root` -> `Hips`) — is folded
// into its child: the child becomes the root, with
//   rootPosition = P_carrier + R_carrier * P_child,  R_root = R_carrier * R_child.
// Any other animated non-root position is an error. Errors are momask::Error naming the file,
// the line and what was expected.
//
// Writer: our skeleton, 6 channels on the root (Xposition Yposition Zposition + rotations),
// 3 rotation channels elsewhere, each joint in its Joint::rotationOrder, degrees, 6 decimals.
// Re-reading the output gives the same skeleton and motion (within float precision).
#include <filesystem>
#include <string>

#include "engine/motion/Motion.h"

namespace momask::motion {

// `sourceName` is used in error messages (a path, or e.g. "<memory>").
Motion parseBvh(const std::string& text, const std::string& sourceName = "<memory>");
Motion readBvh(const std::filesystem::path& path);

std::string formatBvh(const Motion& motion);
// Atomic: writes PATH.tmp then renames over PATH.
void writeBvh(const Motion& motion, const std::filesystem::path& path);

}  // namespace momask::motion
