#pragma once
// Placing one clip where another ended: facing and root XZ (Timeline::render's root alignment).
//
// Facing of a frame: the FeatureCodec's across vector (Lshoulder - Rshoulder) + (Lhip - Rhip) from
// forward kinematics, summed over the frame and up to `radius` frames either side (clamped to the
// motion), turned to forward = across x (0, 1, 0); angle atan2(fwd.x, fwd.z) radians, 0 = facing +Z,
// positive towards +X. Skeletons without the codec's shoulder/hip joints use the root rotation's
// heading (motion::headingAngle) at that frame.
#include "engine/motion/Motion.h"

namespace momask::timeline {

// Radians in (-pi, pi].
float facingAt(const motion::Motion& motion, int frame, int radius = 2);

// A rigid placement about +Y: p' = R (p - pivot) + target (XZ only; heights are kept), R = quatAboutY(yaw).
struct Placement {
    float yaw = 0.0f;              // radians about +Y
    glm::vec2 pivotXZ{0.0f};       // cm, turned about
    glm::vec2 targetXZ{0.0f};      // cm, where the pivot goes
};

// The placement that gives `next`'s frame `nextFrame` the facing and root XZ of `previous`'s frame
// `previousFrame`.
Placement alignmentOf(const motion::Motion& previous, int previousFrame, const motion::Motion& next, int nextFrame);
// Applies it to every frame (root rotation and root position).
motion::Motion place(const motion::Motion& motion, const Placement& placement);

}  // namespace momask::timeline
