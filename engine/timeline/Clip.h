#pragma once
// One motion on the timeline's track.
//
// A clip shares its full motion (std::shared_ptr<const Motion>: copying a clip, and so an undo
// snapshot of a whole timeline, never copies frames) and plays the frames [trimFirst, trimLast) of it.
// Trim frames count in the clip's own motion (at its own fps, which may differ from the timeline's:
// the timeline resamples when it renders).
#include <memory>
#include <optional>
#include <string>

#include "engine/motion/Motion.h"
#include "engine/timeline/GenerationSettings.h"

namespace momask::timeline {

struct Clip {
    std::string id;       // stable, unique on its timeline ("clip-7"); Timeline assigns one when empty
    std::string name;     // shown in the UI ("wave", "walk.bvh")
    std::string source;   // the prompt text of a generated clip, or the path of an imported file
    std::optional<GenerationSettings> settings;   // present for generated clips
    std::shared_ptr<const motion::Motion> motion;  // the full motion (never null on a timeline)
    int trimFirst = 0;    // first played frame of `motion`
    int trimLast = 0;     // one past the last played frame; 0 on a new clip means "to the end"

    int trimmedFrames() const { return trimLast - trimFirst; }
    // A clip playing all of `motion`.
    static Clip fromMotion(std::shared_ptr<const motion::Motion> motion, std::string name, std::string source = {});
    // "clip 2 ('wave', id clip-3)" for error messages; `index` is its place on the track.
    std::string describe(int index) const;
};

}  // namespace momask::timeline
