#pragma once
// What Timeline::render() produces: one motion for the whole track, where each output frame came
// from, and where the seams are.
#include <string>
#include <vector>

#include "engine/motion/Motion.h"
#include "engine/timeline/Transition.h"

namespace momask::timeline {

// Where output frame t came from. Source frames count in the clip's own motion (its own fps, so
// fractional when the clip was resampled to the timeline fps).
struct FrameSource {
    int clip = -1;              // index of the clip on the track (in a window: the incoming clip i+1)
    float sourceFrame = 0.0f;   // frame of that clip's full motion
    int previousClip = -1;      // in a Blend/Inbetween window: the outgoing clip i, else -1
    float previousSourceFrame = 0.0f;
    float weight = 1.0f;        // weight of `clip` in the crossfade (1 outside windows)
    bool generated = false;     // the frame is the in-betweening model's (Transition::generated)
};

// The seam of transition i (between clips i and i+1), in output frames.
struct Seam {
    int transition = 0;
    TransitionKind kind = TransitionKind::Cut;
    int windowFirst = 0;          // first output frame of the window (Cut: clip i+1's first frame)
    int windowFrames = 0;         // W actually used (0 for Cut; clamped to fit both clips)
    bool inbetweenMissing = false;   // Inbetween without a usable `generated`: rendered as Blend
    bool windowClamped = false;      // W is shorter than the transition asked for
    int plantedFootFrames = 0;       // foot-frames solved by IK around this seam (both feet counted)
};

struct RenderedTrack {
    motion::Motion motion;             // the whole track at the timeline fps, our skeleton (cm)
    std::vector<FrameSource> frames;   // [motion.frameCount()]
    std::vector<Seam> seams;           // [clips - 1]
    std::vector<int> clipStart;        // [clips] first output frame that belongs to clip i (after its incoming window)
    std::vector<std::string> notes;    // human-readable warnings (fallbacks, clamped windows, feet not planted)
};

}  // namespace momask::timeline
