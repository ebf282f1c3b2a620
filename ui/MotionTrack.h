#pragma once
// A motion prepared for the viewport: forward kinematics of every frame (world cm) and the feet in
// contact with the floor per frame (FeatureCodec's contact rule: foot joint low and slow).
#include <array>
#include <vector>

#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Motion.h"

namespace momask::ui {

class MotionTrack {
public:
    explicit MotionTrack(motion::Motion motion);

    const motion::Motion& motion() const { return motion_; }
    int frameCount() const { return motion_.frameCount(); }
    // Frames are clamped to [0, frameCount).
    const motion::GlobalPose& pose(int frame) const;
    // World positions of the foot joints in contact at `frame`; none for skeletons whose feet the
    // codec does not recognise.
    std::vector<glm::vec3> contacts(int frame) const;
    // The root's path on the floor (y = 0), one point per frame.
    std::vector<glm::vec3> rootTrail() const;

private:
    motion::Motion motion_;
    std::vector<motion::GlobalPose> poses_;        // [T]
    std::array<int, 4> feet_{-1, -1, -1, -1};      // foot joints, FeatureCodec order
    std::vector<std::array<bool, 4>> contact_;     // [T], empty when the feet are unknown
};

}  // namespace momask::ui
