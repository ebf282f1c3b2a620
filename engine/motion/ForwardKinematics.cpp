#include "engine/motion/ForwardKinematics.h"

namespace momask::motion {

GlobalPose forwardKinematics(const Motion& motion, int frame) {
    const Skeleton& skel = motion.skeleton();
    const int J = skel.jointCount();
    GlobalPose pose{std::vector<glm::quat>(J), std::vector<glm::vec3>(J)};
    for (int j = 0; j < J; ++j) {
        const int p = skel.parent(j);
        const glm::quat& r = motion.localRotation(frame, j);
        if (p < 0) {
            pose.orientations[j] = r;
            pose.positions[j] = motion.rootPosition(frame);
        } else {
            pose.orientations[j] = pose.orientations[p] * r;
            pose.positions[j] = pose.positions[p] + pose.orientations[p] * skel.joint(j).offset;
        }
    }
    return pose;
}

std::vector<std::vector<glm::vec3>> jointPositions(const Motion& motion) {
    std::vector<std::vector<glm::vec3>> out(motion.frameCount());
    for (int t = 0; t < motion.frameCount(); ++t) out[t] = forwardKinematics(motion, t).positions;
    return out;
}

}  // namespace momask::motion
