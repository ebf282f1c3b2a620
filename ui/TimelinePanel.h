#pragma once
// The timeline strip (one track): clips as boxes sized by their duration, the transitions between
// them, the playhead; below it the selected clip's or transition's properties. The panel edits
// nothing itself: it returns the user's request as a TimelineAction for StudioApp to apply through
// the undo stack (every edit undoable) or to start as a job.
#include <string>

#include "engine/timeline/RenderedTrack.h"
#include "engine/timeline/Timeline.h"

namespace momask::ui {

struct TimelineAction {
    enum class Kind {
        None,
        Seek,              // frame: playhead to this output frame
        AddCurrent,        // append the motion shown in the viewport as a clip
        Remove, MoveLeft, MoveRight, Duplicate,
        Trim,              // first, last: trim of `clip`, in its frames
        Rename,            // text
        Regenerate,        // text: prompt; a new motion for `clip` (same length)
        RegenerateRange,   // text: prompt; from, to: seconds of the clip (its full motion)
        SetTransition,     // transition: the new settings of transition `clip`
        GenerateInbetween, // the model fills transition `clip`'s window
    };
    Kind kind = Kind::None;
    int clip = -1;   // the clip (or transition) the action is about
    int frame = 0, first = 0, last = 0;
    float from = 0.0f, to = 0.0f;
    std::string text;
    timeline::Transition transition;
};

class TimelinePanel {
public:
    // busy: a generation job runs (jobs are disabled); canAdd: the viewport shows a motion to add.
    TimelineAction draw(const timeline::Timeline& timeline, const timeline::RenderedTrack* track, int playheadFrame, bool busy,
                        bool canAdd);
    int selectedClip() const { return selectedClip_; }

private:
    TimelineAction drawStrip(const timeline::Timeline& timeline, const timeline::RenderedTrack* track, int playheadFrame);
    TimelineAction drawClip(const timeline::Timeline& timeline, bool busy);
    TimelineAction drawTransition(const timeline::Timeline& timeline, bool busy);
    // Loads the edit buffers from the selection when it changed (or after `forget`).
    void syncBuffers(const timeline::Timeline& timeline);

public:
    // The timeline changed under the panel (undo, a job): reload its buffers next frame.
    void forget() { bufferFor_ = -2; }

private:

    int selectedClip_ = -1, selectedTransition_ = -1;
    int bufferFor_ = -2;   // selection whose text the buffers hold
    char name_[256] = {}, prompt_[1024] = {}, rangePrompt_[1024] = {}, transitionPrompt_[1024] = {};
    float rangeFrom_ = 0.0f, rangeTo_ = 1.0f, windowDraft_ = 0.5f;
    int trimDraft_[2] = {0, 0};
};

}  // namespace momask::ui
