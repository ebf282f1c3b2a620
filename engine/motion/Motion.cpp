#include "engine/motion/Motion.h"

#include "engine/util/Error.h"

namespace momask::motion {

Motion::Motion(Skeleton skeleton, int frameCount, float fps)
    : skeleton_(std::move(skeleton)), frames_(frameCount), fps_(fps),
      rotations_(static_cast<size_t>(frameCount) * skeleton_.jointCount(), glm::quat(1, 0, 0, 0)),
      root_(static_cast<size_t>(frameCount), skeleton_.jointCount() > 0 ? skeleton_.joint(0).offset : glm::vec3(0)) {
    if (frameCount < 0) throw Error("motion: negative frame count");
    if (!(fps > 0.0f)) throw Error("motion: frame rate must be positive");
}

Motion Motion::slice(int first, int count) const {
    if (first < 0 || count < 0 || first + count > frames_)
        throw Error("motion: slice [" + std::to_string(first) + ", " + std::to_string(first + count) +
                    ") is outside 0.." + std::to_string(frames_));
    Motion out(skeleton_, count, fps_);
    for (int t = 0; t < count; ++t) {
        out.root_[t] = root_[first + t];
        for (int j = 0; j < jointCount(); ++j) out.localRotation(t, j) = localRotation(first + t, j);
    }
    return out;
}

}  // namespace momask::motion
