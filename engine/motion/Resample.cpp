#include "engine/motion/Resample.h"

#include <algorithm>
#include <cmath>

#include "engine/util/Error.h"

namespace momask::motion {

Motion resample(const Motion& motion, float targetFps) {
    if (!(targetFps > 0.0f) || !std::isfinite(targetFps))
        throw Error("resample: target frame rate must be a positive number of frames per second, got " +
                    std::to_string(targetFps));
    const int sourceFrames = motion.frameCount();
    const double ratio = static_cast<double>(motion.fps()) / targetFps;   // source frames per output frame
    const int frames = sourceFrames == 0 ? 0 : std::max(1, static_cast<int>(std::lround(sourceFrames / ratio)));
    Motion out(motion.skeleton(), frames, targetFps);
    for (int i = 0; i < frames; ++i) {
        const double s = std::min(i * ratio, static_cast<double>(sourceFrames - 1));
        const int a = static_cast<int>(s), b = std::min(a + 1, sourceFrames - 1);
        const float w = static_cast<float>(s - a);
        out.rootPosition(i) = glm::mix(motion.rootPosition(a), motion.rootPosition(b), w);
        for (int j = 0; j < motion.jointCount(); ++j) {
            const glm::quat& qa = motion.localRotation(a, j);
            glm::quat qb = motion.localRotation(b, j);
            if (glm::dot(qa, qb) < 0.0f) qb = -qb;   // shortest path
            out.localRotation(i, j) = glm::normalize(glm::slerp(qa, qb, w));
        }
    }
    return out;
}

}  // namespace momask::motion
