#include "engine/timeline/Timeline.h"

#include <cmath>

#include "engine/util/Error.h"

namespace momask::timeline {
namespace {

void checkFps(float fps) {
    if (!(fps > 0.0f) || !std::isfinite(fps)) throw Error("timeline: fps must be positive and finite, got " + std::to_string(fps));
}

void checkTransition(const Transition& t, int index) {
    const std::string where = "timeline: transition " + std::to_string(index);
    if (t.kind != TransitionKind::Cut && (!(t.windowSeconds > 0.0f) || !std::isfinite(t.windowSeconds) || t.windowSeconds > 10.0f))
        throw Error(where + ": window must be more than 0 and at most 10 seconds, got " + std::to_string(t.windowSeconds));
    if (t.generated && t.generated->frameCount() <= 0) throw Error(where + ": the generated window has no frames");
}

}  // namespace

Timeline::Timeline(float fps) : fps_(fps) { checkFps(fps); }

void Timeline::setFps(float fps) {
    checkFps(fps);
    fps_ = fps;
    for (int i = 0; i < static_cast<int>(transitions_.size()); ++i) clearGenerated(i);
}

void Timeline::checkIndex(int index, const char* what) const {
    if (index < 0 || index >= clipCount())
        throw Error(std::string("timeline: ") + what + ": no clip at index " + std::to_string(index) + " (" +
                    std::to_string(clipCount()) + " clips)");
}

const Clip& Timeline::clip(int index) const {
    checkIndex(index, "clip");
    return clips_[index];
}

const Transition& Timeline::transition(int index) const {
    if (index < 0 || index >= static_cast<int>(transitions_.size()))
        throw Error("timeline: no transition " + std::to_string(index) + " (" + std::to_string(transitions_.size()) + " transitions)");
    return transitions_[index];
}

const motion::Skeleton& Timeline::skeleton() const {
    if (clips_.empty()) throw Error("timeline: no clips, so no skeleton yet");
    return clips_.front().motion->skeleton();
}

int Timeline::indexOf(const std::string& id) const {
    for (int i = 0; i < clipCount(); ++i)
        if (clips_[i].id == id) return i;
    return -1;
}

float Timeline::durationSeconds() const {
    double seconds = 0.0;
    for (const Clip& c : clips_) seconds += c.trimmedFrames() / static_cast<double>(c.motion->fps());
    for (const Transition& t : transitions_) seconds -= t.windowFrames(fps_) / static_cast<double>(fps_);
    return static_cast<float>(std::max(0.0, seconds));
}

// `index` is where the clip is (or will be) for the message; `ignoreId`: the clip's own id when replacing.
void Timeline::checkClip(const Clip& c, int index, const std::string& ignoreId) const {
    const std::string where = "timeline: " + c.describe(index);
    if (!c.motion) throw Error(where + ": has no motion");
    if (c.motion->frameCount() < 2) throw Error(where + ": its motion has " + std::to_string(c.motion->frameCount()) + " frames (at least 2 needed)");
    if (c.motion->jointCount() == 0) throw Error(where + ": its motion has no joints");
    if (c.trimFirst < 0 || c.trimLast > c.motion->frameCount() || c.trimLast - c.trimFirst < 2)
        throw Error(where + ": trim [" + std::to_string(c.trimFirst) + ", " + std::to_string(c.trimLast) +
                    ") must lie in 0.." + std::to_string(c.motion->frameCount()) + " and hold at least 2 frames");
    for (const Clip& other : clips_)
        if (!c.id.empty() && other.id == c.id && other.id != ignoreId) throw Error(where + ": id is already used on this timeline");
    // The skeleton rule: compared with any clip other than the one being replaced.
    for (const Clip& other : clips_) {
        if (other.id == ignoreId && !ignoreId.empty()) continue;
        if (!c.motion->skeleton().sameAs(other.motion->skeleton()))
            throw Error(where + ": its skeleton (" + std::to_string(c.motion->jointCount()) + " joints, root '" +
                        c.motion->skeleton().joint(0).name + "') differs from the timeline's (" +
                        std::to_string(other.motion->jointCount()) + " joints, root '" + other.motion->skeleton().joint(0).name +
                        "'); all clips must share one skeleton");
        break;
    }
}

std::string Timeline::freshId() {
    for (;;) {
        std::string id = "clip-" + std::to_string(nextId_++);
        if (indexOf(id) < 0) return id;
    }
}

void Timeline::clearGenerated(int transition) {
    if (transition >= 0 && transition < static_cast<int>(transitions_.size())) transitions_[transition].generated.reset();
}

std::string Timeline::add(Clip clip, const Transition& incoming) { return insert(clipCount(), std::move(clip), incoming); }

std::string Timeline::insert(int index, Clip clip, const Transition& incoming) {
    if (index < 0 || index > clipCount())
        throw Error("timeline: insert: index " + std::to_string(index) + " is outside 0.." + std::to_string(clipCount()));
    if (clip.motion && clip.trimLast == 0 && clip.trimFirst == 0) clip.trimLast = clip.motion->frameCount();
    checkClip(clip, index, "");
    if (!clips_.empty()) checkTransition(incoming, std::max(0, index - 1));
    if (clip.id.empty()) clip.id = freshId();
    const std::string id = clip.id;
    if (!clips_.empty()) {
        Transition t = incoming;
        t.generated.reset();
        // Inserting inside the track splits slot index-1: the new slot takes its place and the old one,
        // shifted to index, now joins the new clip to the next, so its generated window is stale.
        if (index > 0 && index < clipCount()) clearGenerated(index - 1);
        transitions_.insert(transitions_.begin() + std::max(0, index - 1), t);
    }
    clips_.insert(clips_.begin() + index, std::move(clip));
    return id;
}

void Timeline::remove(int index) {
    checkIndex(index, "remove");
    if (!transitions_.empty()) {
        transitions_.erase(transitions_.begin() + (index > 0 ? index - 1 : 0));
        // The surviving slot after the gap now joins different clips (removing clip 0 changes no pair).
        if (index > 0) clearGenerated(index - 1);
    }
    clips_.erase(clips_.begin() + index);
}

void Timeline::move(int from, int to) {
    checkIndex(from, "move");
    checkIndex(to, "move (destination)");
    if (from == to) return;
    Clip c = std::move(clips_[from]);
    clips_.erase(clips_.begin() + from);
    clips_.insert(clips_.begin() + to, std::move(c));
    const int lo = std::min(from, to), hi = std::max(from, to);
    for (int s = lo - 1; s <= hi; ++s) clearGenerated(s);
}

void Timeline::trim(int index, int first, int last) {
    checkIndex(index, "trim");
    Clip c = clips_[index];
    c.trimFirst = first;
    c.trimLast = last;
    checkClip(c, index, c.id);
    clips_[index] = std::move(c);
    clearGenerated(index - 1);
    clearGenerated(index);
}

std::string Timeline::duplicate(int index) {
    checkIndex(index, "duplicate");
    Clip copy = clips_[index];
    copy.id.clear();
    copy.name += " copy";
    return insert(index + 1, std::move(copy));
}

void Timeline::rename(int index, const std::string& name) {
    checkIndex(index, "rename");
    clips_[index].name = name;
}

void Timeline::setTransition(int index, Transition t) {
    if (index < 0 || index >= static_cast<int>(transitions_.size()))
        throw Error("timeline: set transition: no transition " + std::to_string(index) + " (" +
                    std::to_string(transitions_.size()) + " transitions between " + std::to_string(clipCount()) + " clips)");
    checkTransition(t, index);
    if (t.generated && !t.generated->skeleton().sameAs(skeleton()))
        throw Error("timeline: transition " + std::to_string(index) + " (" + clips_[index].describe(index) + " -> " +
                    clips_[index + 1].describe(index + 1) + "): the generated window's skeleton differs from the timeline's");
    transitions_[index] = std::move(t);
}

void Timeline::replaceMotion(int index, std::shared_ptr<const motion::Motion> m, const std::optional<GenerationSettings>& settings) {
    checkIndex(index, "replace motion");
    Clip c = clips_[index];
    c.motion = std::move(m);
    c.trimFirst = 0;
    c.trimLast = c.motion ? c.motion->frameCount() : 0;
    if (settings) c.settings = settings;
    checkClip(c, index, c.id);
    clips_[index] = std::move(c);
    clearGenerated(index - 1);
    clearGenerated(index);
}

}  // namespace momask::timeline
