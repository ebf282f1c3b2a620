#include "engine/timeline/FootPlanter.h"

#include <algorithm>

#include "engine/motion/ForwardKinematics.h"
#include "engine/timeline/TwoBoneIk.h"
#include "engine/util/Error.h"

namespace momask::timeline {

FootPlanter::FootPlanter(const motion::Skeleton& skeleton) : codec_(skeleton) {
    for (int side = 0; side < 2; ++side) {
        Leg& leg = legs_[side];
        leg.ankle = codec_.feet().joints[side * 2];
        leg.knee = skeleton.parent(leg.ankle);
        leg.hip = leg.knee >= 0 ? skeleton.parent(leg.knee) : -1;
        if (leg.hip <= 0)
            throw Error("foot planting: ankle '" + skeleton.joint(leg.ankle).name + "' needs a knee and a hip joint above it");
    }
}

FootFlags FootPlanter::contacts(const motion::Motion& m) const {
    FootFlags flags;
    if (m.frameCount() < 2) {
        flags[0].assign(m.frameCount(), false);
        flags[1].assign(m.frameCount(), false);
        return flags;
    }
    return contacts(codec_.encode(m));
}

FootFlags FootPlanter::contacts(const features::FeatureRows& rows) {
    FootFlags flags;
    for (int side = 0; side < 2; ++side) {
        flags[side].resize(rows.frames);
        for (int t = 0; t < rows.frames; ++t) flags[side][t] = rows.row(t)[rows.layout.contactOffset() + side * 2] > 0.5f;
    }
    return flags;
}

void FootPlanter::solve(motion::Motion& m, int frame, int side, const glm::vec3& target) const {
    const Leg& leg = legs_[side];
    const motion::GlobalPose pose = motion::forwardKinematics(m, frame);
    glm::vec3 across = pose.positions[legs_[0].hip] - pose.positions[legs_[1].hip];
    across.y = 0.0f;
    const glm::vec3 forward = glm::length(across) > 1e-6f ? glm::normalize(glm::cross(across, glm::vec3(0, 1, 0))) : glm::vec3(0, 0, 1);
    LegPose in;
    in.hip = pose.positions[leg.hip];
    in.knee = pose.positions[leg.knee];
    in.ankle = pose.positions[leg.ankle];
    in.hipRotation = pose.orientations[leg.hip];
    in.kneeRotation = pose.orientations[leg.knee];
    const LegPose out = solveTwoBoneIk(in, target, forward);
    const int hipParent = m.skeleton().parent(leg.hip);
    m.localRotation(frame, leg.hip) = glm::normalize(glm::inverse(pose.orientations[hipParent]) * out.hipRotation);
    m.localRotation(frame, leg.knee) = glm::normalize(glm::inverse(out.hipRotation) * out.kneeRotation);
    m.localRotation(frame, leg.ankle) = glm::normalize(glm::inverse(out.kneeRotation) * pose.orientations[leg.ankle]);
}

int FootPlanter::plant(motion::Motion& m, const FootFlags& flags, int easeFrames) const {
    const int T = m.frameCount();
    int solved = 0;
    for (int side = 0; side < 2; ++side) {
        const std::vector<bool>& f = flags[side];
        const int n = std::min(T, static_cast<int>(f.size()));
        int t = 0;
        while (t < n) {
            if (!f[t]) {
                ++t;
                continue;
            }
            const int start = t;
            const glm::vec3 held = motion::forwardKinematics(m, start).positions[legs_[side].ankle];
            for (; t < n && f[t]; ++t, ++solved) solve(m, t, side, held);
            for (int k = 0; k < easeFrames && t + k < T && !(t + k < n && f[t + k]); ++k, ++solved) {
                const float x = (k + 1.0f) / (easeFrames + 1.0f), w = x * x * (3.0f - 2.0f * x);
                const glm::vec3 free = motion::forwardKinematics(m, t + k).positions[legs_[side].ankle];
                solve(m, t + k, side, glm::mix(held, free, w));
            }
        }
    }
    return solved;
}

}  // namespace momask::timeline
