#include "engine/features/RoundTrip.h"

#include <string>

#include "engine/features/FeatureCodec.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/util/Error.h"

namespace momask::features {

PositionError comparePositions(const motion::Motion& reference, const motion::Motion& candidate) {
    if (reference.jointCount() != candidate.jointCount() || reference.frameCount() != candidate.frameCount())
        throw Error("round trip: motions differ in shape (" + std::to_string(reference.frameCount()) + " x " +
                    std::to_string(reference.jointCount()) + " vs " + std::to_string(candidate.frameCount()) + " x " +
                    std::to_string(candidate.jointCount()) + " frames x joints)");
    PositionError e;
    e.frames = reference.frameCount();
    e.joints = reference.jointCount();
    double sum = 0.0;
    for (int t = 0; t < e.frames; ++t) {
        const auto a = motion::forwardKinematics(reference, t).positions;
        const auto b = motion::forwardKinematics(candidate, t).positions;
        for (int j = 0; j < e.joints; ++j) {
            const glm::dvec3 d = glm::dvec3(a[j]) - glm::dvec3(b[j]);
            const double dist = glm::length(d);
            sum += dist;
            if (dist > e.maxCm) {
                e.maxCm = dist;
                e.worstFrame = t;
                e.worstJoint = j;
            }
        }
    }
    const double count = static_cast<double>(e.frames) * e.joints;
    e.meanCm = count > 0 ? sum / count : 0.0;
    return e;
}

PositionError motionRoundTrip(const motion::Motion& source) {
    const FeatureCodec codec(source.skeleton());
    FeatureAnchor anchor;
    const FeatureRows rows = codec.encode(source, &anchor);
    const motion::Motion decoded = codec.decode(rows, source.fps(), &anchor);
    const motion::Motion reread = motion::parseBvh(motion::formatBvh(decoded), "<round trip>");
    return comparePositions(source, reread);
}

PositionError bvhRoundTrip(const std::filesystem::path& path) {
    const motion::Motion source = motion::readBvh(path);   // its errors already name the file
    try {
        return motionRoundTrip(source);
    } catch (const Error& e) {
        throw errorAt(path.string(), 0, e.what());
    }
}

}  // namespace momask::features
