#include "engine/timeline/Clip.h"

namespace momask::timeline {

Clip Clip::fromMotion(std::shared_ptr<const motion::Motion> motion, std::string name, std::string source) {
    Clip c;
    c.name = std::move(name);
    c.source = std::move(source);
    c.trimLast = motion ? motion->frameCount() : 0;
    c.motion = std::move(motion);
    return c;
}

std::string Clip::describe(int index) const {
    std::string s = "clip " + std::to_string(index) + " ('" + name + "'";
    if (!id.empty()) s += ", id " + id;
    return s + ")";
}

}  // namespace momask::timeline
