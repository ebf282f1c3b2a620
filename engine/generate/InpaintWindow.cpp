#include "engine/generate/InpaintWindow.h"

#include <algorithm>
#include <string>

#include "engine/util/Error.h"

namespace momask::generate {

InpaintSegment chooseInpaintSegment(int clipFrames, int first, int last, int maxFrames, int frameUnit) {
    if (first < 0 || last <= first || last > clipFrames)
        throw Error("inpaint: the window [" + std::to_string(first) + ", " + std::to_string(last) + ") frames is not inside the clip's " +
                    std::to_string(clipFrames) + " frames");
    const int frames = std::min(clipFrames, maxFrames) / frameUnit * frameUnit;
    if (frames < frameUnit)
        throw Error("inpaint: the clip has " + std::to_string(clipFrames) + " frames, fewer than the model's unit of " +
                    std::to_string(frameUnit));
    if (last - first > frames)
        throw Error("inpaint: the window of " + std::to_string(last - first) + " frames is longer than the " + std::to_string(frames) +
                    " frames the model can decode at once");
    InpaintSegment s;
    s.frames = frames;
    s.start = std::clamp((first + last) / 2 - frames / 2, 0, clipFrames - frames);
    s.windowFirst = first - s.start;
    s.windowLast = last - s.start;
    return s;
}

std::vector<bool> keptSlots(const model::TokenLayout& layout, int latentLength, int downFactor, int windowFirst, int windowLast,
                            int keepScales) {
    if (keepScales < 0 || keepScales > layout.scaleCount())
        throw Error("inpaint: keep scales " + std::to_string(keepScales) + " must be in [0, " + std::to_string(layout.scaleCount()) +
                    "], the model's scale count");
    std::vector<bool> keep(static_cast<size_t>(layout.totalSlots()), false);
    for (int i = 0; i < layout.scaleCount(); ++i) {
        const int span = layout.scales[i] * downFactor;   // frames per token of this scale
        for (int k = 0; k < layout.validTokens(i, latentLength); ++k) {
            const int from = k * span, to = (k + 1) * span;
            keep[static_cast<size_t>(layout.firstSlot(i) + k)] = i < keepScales || to <= windowFirst || from >= windowLast;
        }
    }
    return keep;
}

}  // namespace momask::generate
