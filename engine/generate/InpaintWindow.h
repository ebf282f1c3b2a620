#pragma once
// Temporal inpainting for multi-scale tokens (which the reference implementation lacks): which
// stretch of a clip the model sees, and which token slots it keeps.
//
// Segment: the model decodes at most maxFrames frames in multiples of the frame unit, so a window
// [first, last) of a longer clip is regenerated inside a segment of the clip around it: as long as
// possible (min(clip, maxFrames) rounded down to the unit), centred on the window, clamped to the
// clip. The tokens outside the window carry the context.
// Kept slots: token k of scale i (factor s_i) covers latent steps [k s_i, (k + 1) s_i), i.e. frames
// [k s_i d, (k + 1) s_i d) of the segment (d = the tokenizer's down-sampling, 4). A valid token is
// kept iff that span does not overlap the window; at every scale the overlapping tokens are
// re-masked, so the coarse scales re-plan the window while the fine ones stay around it.
// keepScales > 0 also keeps every token of the coarsest keepScales scales inside the window: the
// window keeps the clip's path and the gist of its poses and only its detail is regenerated (and it
// tells what each scale carries: `momask eval scales`).
#include <vector>

#include "engine/model/TokenLayout.h"

namespace momask::generate {

struct InpaintSegment {
    int start = 0;    // first frame of the segment in the clip
    int frames = 0;   // segment length, a multiple of the frame unit
    int windowFirst = 0, windowLast = 0;   // the window in segment frames, [first, last)
};

// Throws momask::Error unless 0 <= first < last <= clipFrames, the clip has at least one frame
// unit, and the window fits in maxFrames.
InpaintSegment chooseInpaintSegment(int clipFrames, int first, int last, int maxFrames, int frameUnit);

// [layout.totalSlots()] true for the slots decoding keeps: valid tokens outside the window, and every
// valid token of the scales i < keepScales. Throws momask::Error unless 0 <= keepScales <= scale count.
std::vector<bool> keptSlots(const model::TokenLayout& layout, int latentLength, int downFactor, int windowFirst, int windowLast,
                            int keepScales = 0);

}  // namespace momask::generate
