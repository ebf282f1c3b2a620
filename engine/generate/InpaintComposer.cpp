#include "engine/generate/InpaintComposer.h"

#include <algorithm>
#include <cmath>

#include "engine/motion/Rotation.h"
#include "engine/util/Error.h"

namespace momask::generate {
namespace {

float wrapAngle(float a) {
    const float pi = glm::pi<float>();
    while (a > pi) a -= 2.0f * pi;
    while (a <= -pi) a += 2.0f * pi;
    return a;
}

// frame t of `from` into `to`, weight w of `from` (w = 0: `to` unchanged).
void blendInto(motion::Motion& to, const motion::Motion& from, int t, float w) {
    for (int j = 0; j < to.jointCount(); ++j)
        to.localRotation(t, j) = glm::normalize(glm::slerp(to.localRotation(t, j), from.localRotation(t, j), w));
    to.rootPosition(t) = glm::mix(to.rootPosition(t), from.rootPosition(t), w);
}

}  // namespace

motion::Motion composeInpainted(const motion::Motion& clip, const motion::Motion& decodedSegment, const InpaintSegment& segment,
                                int fadeFrames) {
    if (decodedSegment.frameCount() != segment.frames || decodedSegment.jointCount() != clip.jointCount())
        throw Error("inpaint: the decoded segment has " + std::to_string(decodedSegment.frameCount()) + " frames of " +
                    std::to_string(decodedSegment.jointCount()) + " joints, expected " + std::to_string(segment.frames) + " of " +
                    std::to_string(clip.jointCount()));
    const int first = segment.start + segment.windowFirst, last = segment.start + segment.windowLast;
    const int segmentEnd = segment.start + segment.frames;
    auto decodedAt = [&](int clipFrame) { return clipFrame - segment.start; };

    // 1. placement at the frame before the window.
    const int before = first > segment.start ? first - 1 : first;
    const float yaw = wrapAngle(motion::headingAngle(clip.localRotation(before, 0)) -
                                motion::headingAngle(decodedSegment.localRotation(decodedAt(before), 0)));
    const glm::quat turn = motion::quatAboutY(yaw);
    const glm::vec3 pivot = decodedSegment.rootPosition(decodedAt(before)), anchor = clip.rootPosition(before);
    auto placedRoot = [&](int clipFrame) { return anchor + turn * (decodedSegment.rootPosition(decodedAt(clipFrame)) - pivot); };
    auto placedRotation = [&](int clipFrame) { return glm::normalize(turn * decodedSegment.localRotation(decodedAt(clipFrame), 0)); };

    // 2. what is left to meet the clip after the window.
    const int after = last < segmentEnd ? last : last - 1;
    const glm::vec3 offset = clip.rootPosition(after) - placedRoot(after);
    const float headingLeft =
        wrapAngle(motion::headingAngle(clip.localRotation(after, 0)) - motion::headingAngle(placedRotation(after)));

    motion::Motion out = clip;
    motion::Motion regenerated = clip;   // the window as the model made it, placed (outside: the clip)
    for (int t = first; t < last; ++t) {
        const float u = after > before ? static_cast<float>(t - before) / static_cast<float>(after - before) : 1.0f;
        for (int j = 1; j < clip.jointCount(); ++j) regenerated.localRotation(t, j) = decodedSegment.localRotation(decodedAt(t), j);
        regenerated.localRotation(t, 0) = glm::normalize(motion::quatAboutY(u * headingLeft) * placedRotation(t));
        regenerated.rootPosition(t) = placedRoot(t) + u * offset;
    }

    // 3. crossfades at the inner edges.
    const int fade = std::clamp(fadeFrames, 0, (last - first) / 3);
    for (int t = first; t < last; ++t) {
        float w = 1.0f;
        if (first > 0 && t < first + fade) w = std::min(w, static_cast<float>(t - first + 1) / static_cast<float>(fade + 1));
        if (last < clip.frameCount() && t >= last - fade) w = std::min(w, static_cast<float>(last - t) / static_cast<float>(fade + 1));
        blendInto(out, regenerated, t, w);
    }
    return out;
}

}  // namespace momask::generate
