#pragma once
// Timelines made in code for the timeline, project and export tests (synthetic motions only).
#include <memory>

#include "engine/SyntheticMotion.h"
#include "engine/timeline/Timeline.h"

namespace momask::test {

inline std::shared_ptr<const motion::Motion> shared(motion::Motion m) { return std::make_shared<const motion::Motion>(std::move(m)); }

inline timeline::Clip clipOf(motion::Motion m, const std::string& name) {
    return timeline::Clip::fromMotion(shared(std::move(m)), name, name + ".bvh");
}

// walk, wave, walk (90 frames each at 30 fps) on bandaiLikeCharacter, joined by `kind`.
inline timeline::Timeline walkWaveWalk(timeline::TransitionKind kind, int frames = 90) {
    const SyntheticCharacter c = bandaiLikeCharacter();
    timeline::Timeline t(30.0f);
    timeline::Transition tr;
    tr.kind = kind;
    t.add(clipOf(walkingMotion(c, frames, 30.0f), "walk"));
    t.add(clipOf(wavingMotion(c, frames, 30.0f), "wave"), tr);
    t.add(clipOf(walkingMotion(c, frames, 30.0f), "walk again"), tr);
    return t;
}

}  // namespace momask::test
