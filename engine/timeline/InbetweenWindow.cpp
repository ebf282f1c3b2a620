#include "engine/timeline/InbetweenWindow.h"

#include "engine/motion/Rotation.h"
#include "engine/util/Error.h"

namespace momask::timeline {

GroundFrame GroundFrame::of(const glm::vec3& rootPosition, const glm::quat& rootRotation) {
    return {glm::vec3(rootPosition.x, 0.0f, rootPosition.z), motion::headingAngle(rootRotation)};
}

glm::vec3 GroundFrame::toWorld(const glm::vec3& local) const { return origin + motion::quatAboutY(heading) * local; }
glm::quat GroundFrame::toWorld(const glm::quat& local) const { return glm::normalize(motion::quatAboutY(heading) * local); }
glm::vec3 GroundFrame::toLocal(const glm::vec3& world) const { return motion::quatAboutY(-heading) * (world - origin); }
glm::quat GroundFrame::toLocal(const glm::quat& world) const { return glm::normalize(motion::quatAboutY(-heading) * world); }

std::shared_ptr<const motion::Motion> captureInbetween(const motion::Motion& track, int windowFirst, int frames) {
    if (windowFirst < 0 || frames <= 0 || windowFirst + frames > track.frameCount())
        throw Error("in-between: window [" + std::to_string(windowFirst) + ", " + std::to_string(windowFirst + frames) +
                    ") is outside the track's " + std::to_string(track.frameCount()) + " frames");
    const GroundFrame frame =
        windowFirst > 0 ? GroundFrame::of(track.rootPosition(windowFirst - 1), track.localRotation(windowFirst - 1, 0)) : GroundFrame{};
    motion::Motion window = track.slice(windowFirst, frames);
    for (int t = 0; t < frames; ++t) {
        window.rootPosition(t) = frame.toLocal(window.rootPosition(t));
        window.localRotation(t, 0) = frame.toLocal(window.localRotation(t, 0));
    }
    return std::make_shared<const motion::Motion>(std::move(window));
}

}  // namespace momask::timeline
