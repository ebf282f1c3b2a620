#include "engine/timeline/Transition.h"

#include <algorithm>
#include <cmath>

#include "engine/util/Error.h"

namespace momask::timeline {

const char* transitionKindName(TransitionKind kind) {
    switch (kind) {
        case TransitionKind::Cut: return "cut";
        case TransitionKind::Blend: return "blend";
        case TransitionKind::Inbetween: return "inbetween";
    }
    return "blend";
}

TransitionKind parseTransitionKind(const std::string& name, const std::string& where) {
    if (name == "cut") return TransitionKind::Cut;
    if (name == "blend") return TransitionKind::Blend;
    if (name == "inbetween") return TransitionKind::Inbetween;
    throw Error(where + ": unknown transition kind '" + name + "' (expected cut, blend or inbetween)");
}

int Transition::windowFrames(float fps) const {
    if (kind == TransitionKind::Cut) return 0;
    return std::max(1, static_cast<int>(std::lround(windowSeconds * fps)));
}

}  // namespace momask::timeline
