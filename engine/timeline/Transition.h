#pragma once
// How clip i flows into clip i+1 on the timeline (a timeline with N clips has N-1 transitions).
//
//   Cut        the next clip is root-aligned (see Timeline::render) and starts right after the
//              previous one: no frames shared, no blending.
//   Blend      root-aligned crossfade: the last W frames of clip i and the first W frames of clip i+1
//              overlap (the track is W frames shorter than the sum), W = round(windowSeconds * fps).
//   Inbetween  the model regenerates the window: laid out exactly like Blend, but the W output frames
//              of the window are `generated` (filled by the in-betweening job). When `generated` is
//              absent or has the wrong frame count / skeleton, the window renders as Blend and the
//              render says so (Seam::inbetweenMissing).
#include <memory>
#include <optional>
#include <string>

#include "engine/motion/Motion.h"

namespace momask::timeline {

enum class TransitionKind { Cut, Blend, Inbetween };

// "cut", "blend", "inbetween"; parseTransitionKind throws momask::Error naming `where` otherwise.
const char* transitionKindName(TransitionKind kind);
TransitionKind parseTransitionKind(const std::string& name, const std::string& where);

struct Transition {
    TransitionKind kind = TransitionKind::Blend;
    float windowSeconds = 0.5f;   // seconds (fps-independent); ignored by Cut; clamped at render time
    std::optional<std::string> prompt;   // Inbetween: the transition prompt (else the next clip's prompt)
    // Inbetween: exactly the window's W frames at the timeline fps, on the timeline's skeleton, relative
    // to the ground frame of the track frame before the window (InbetweenWindow.h: captureInbetween);
    // it replaces output frames [Seam::windowFirst, Seam::windowFirst + W).
    // Edits that change clip i or i+1 (or the window, or the fps) clear it: it would be stale.
    std::shared_ptr<const motion::Motion> generated;

    // Window length in frames at `fps` (0 for Cut), before render's clamping.
    int windowFrames(float fps) const;
};

}  // namespace momask::timeline
