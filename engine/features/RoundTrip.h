#pragma once
// The round trip that proves the feature codec and the BVH writer lose nothing:
//   BVH file -> Motion -> feature rows -> Motion -> BVH text -> Motion,
// compared with the first Motion by world joint positions (FK). The codec's anchor is kept so
// that the result lands where the source was. `momask bvh roundtrip` and the tests use this.
#include <filesystem>

#include "engine/motion/Motion.h"

namespace momask::features {

struct PositionError {
    double maxCm = 0.0;    // largest joint-position distance over all frames and joints (skeleton units, cm)
    double meanCm = 0.0;   // mean of that distance over all frames and joints
    int frames = 0;
    int joints = 0;
    int worstFrame = 0, worstJoint = 0;   // where maxCm was found
};

// Per-joint world-position distance of two motions with the same joint count and frame count
// (throws momask::Error otherwise).
PositionError comparePositions(const motion::Motion& reference, const motion::Motion& candidate);

// Encode + decode with the anchor, write BVH text, parse it back, compare with `source`.
PositionError motionRoundTrip(const motion::Motion& source);
// readBvh(path), then motionRoundTrip. Errors are momask::Error naming the file (and line, for BVH
// syntax), e.g. a skeleton without the joints the codec needs.
PositionError bvhRoundTrip(const std::filesystem::path& path);

}  // namespace momask::features
