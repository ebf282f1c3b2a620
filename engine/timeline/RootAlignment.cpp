#include "engine/timeline/RootAlignment.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/features/FeatureCodec.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Rotation.h"

namespace momask::timeline {
namespace {

std::optional<std::array<int, 4>> facingJoints(const motion::Skeleton& skeleton) {
    try {
        return features::FeatureCodec(skeleton).facingJoints();
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

float wrap(float a) {
    const float pi = 3.14159265358979f;
    while (a > pi) a -= 2.0f * pi;
    while (a <= -pi) a += 2.0f * pi;
    return a;
}

}  // namespace

float facingAt(const motion::Motion& m, int frame, int radius) {
    frame = std::clamp(frame, 0, m.frameCount() - 1);
    const std::optional<std::array<int, 4>> joints = facingJoints(m.skeleton());
    if (!joints) return motion::headingAngle(m.localRotation(frame, 0));
    glm::vec3 across(0.0f);
    for (int t = std::max(0, frame - radius); t <= std::min(m.frameCount() - 1, frame + radius); ++t) {
        const motion::GlobalPose p = motion::forwardKinematics(m, t);
        const std::array<int, 4>& j = *joints;
        glm::vec3 a = (p.positions[j[0]] - p.positions[j[1]]) + (p.positions[j[2]] - p.positions[j[3]]);
        a.y = 0.0f;
        if (glm::length(a) > 1e-8f) across += glm::normalize(a);
    }
    if (glm::length(across) < 1e-8f) return motion::headingAngle(m.localRotation(frame, 0));
    const glm::vec3 fwd = glm::cross(across, glm::vec3(0, 1, 0));
    return std::atan2(fwd.x, fwd.z);
}

Placement alignmentOf(const motion::Motion& previous, int previousFrame, const motion::Motion& next, int nextFrame) {
    Placement p;
    p.yaw = wrap(facingAt(previous, previousFrame) - facingAt(next, nextFrame));
    const glm::vec3 a = previous.rootPosition(previousFrame), b = next.rootPosition(nextFrame);
    p.pivotXZ = {b.x, b.z};
    p.targetXZ = {a.x, a.z};
    return p;
}

motion::Motion place(const motion::Motion& m, const Placement& placement) {
    motion::Motion out = m;
    const glm::quat turn = motion::quatAboutY(placement.yaw);
    for (int t = 0; t < out.frameCount(); ++t) {
        glm::vec3& r = out.rootPosition(t);
        const glm::vec3 d = turn * glm::vec3(r.x - placement.pivotXZ.x, 0.0f, r.z - placement.pivotXZ.y);
        r = glm::vec3(placement.targetXZ.x + d.x, r.y, placement.targetXZ.y + d.z);
        out.localRotation(t, 0) = glm::normalize(turn * out.localRotation(t, 0));
    }
    return out;
}

}  // namespace momask::timeline
