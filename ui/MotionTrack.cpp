#include "ui/MotionTrack.h"

#include <algorithm>

#include "engine/features/FeatureCodec.h"

namespace momask::ui {

MotionTrack::MotionTrack(motion::Motion motion) : motion_(std::move(motion)) {
    for (int t = 0; t < motion_.frameCount(); ++t) poses_.push_back(motion::forwardKinematics(motion_, t));
    try {
        const features::FeatureCodec codec(motion_.skeleton());
        const features::FeatureRows rows = codec.encode(motion_);
        feet_ = codec.feet().joints;
        const int offset = codec.layout().contactOffset();
        for (int t = 0; t < rows.frames; ++t) {
            std::array<bool, 4> c{};
            for (int f = 0; f < 4; ++f) c[f] = rows.row(t)[offset + f] > 0.5f;
            contact_.push_back(c);
        }
    } catch (const std::exception&) {
        contact_.clear();   // a skeleton without recognisable feet or too short a clip: no contact marks
    }
}

const motion::GlobalPose& MotionTrack::pose(int frame) const {
    return poses_[static_cast<size_t>(std::clamp(frame, 0, std::max(0, frameCount() - 1)))];
}

std::vector<glm::vec3> MotionTrack::contacts(int frame) const {
    std::vector<glm::vec3> out;
    if (contact_.empty()) return out;
    const int t = std::clamp(frame, 0, static_cast<int>(contact_.size()) - 1);
    for (int f = 0; f < 4; ++f)
        if (contact_[t][f]) out.push_back(poses_[t].positions[feet_[f]]);
    return out;
}

std::vector<glm::vec3> MotionTrack::rootTrail() const {
    std::vector<glm::vec3> trail;
    for (const motion::GlobalPose& p : poses_) trail.push_back({p.positions[0].x, 0.0f, p.positions[0].z});
    return trail;
}

}  // namespace momask::ui
