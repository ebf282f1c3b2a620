#pragma once
// One track of clips with a transition between each pair (always clips - 1 of them), at one fps.
//
// Editing: every operation validates first and throws momask::Error naming the clip ("timeline:
// clip 2 ('wave', id clip-3): trim [40, 30) is empty") without changing anything (strong
// guarantee), so an UndoStack can snapshot before and drop a failed edit. Clips are addressed by
// their index on the track; ids are stable across edits (indexOf finds one). All clips share one
// skeleton (Skeleton::sameAs, the first clip's); a clip whose motion's fps differs from the timeline's
// is resampled at render time (motion::resample).
//
// Transitions live in slots: transition i is always between the clips at indices i and i+1. Moving or
// removing clips keeps the slots' kinds and windows and clears `generated` in every slot whose
// neighbours changed. Removing clip i drops slot i-1 for i > 0 (keeps the one after it), slot 0 for i = 0.
//
// Rendering (render()):
//   * Root alignment. Clip 0 stays where its motion is. Each later clip is turned about +Y through its
//     first-frame root and translated (height kept) so that its first frame has the facing and the root
//     XZ of the previous clip's reference frame: for Cut the previous clip's last frame (so the first
//     frame of the next clip stands where the previous one ended), for Blend/Inbetween the previous
//     clip's frame at the window start (the two overlap during the window, so they must be aligned
//     where the overlap begins). Facing = the FeatureCodec's across vector
//     (Lshoulder - Rshoulder) + (Lhip - Rhip), rotated to forward (across x +Y), averaged over the
//     reference frame and up to 2 frames either side within the clip (no Gaussian smoothing);
//     0 = facing +Z. Skeletons without the codec's facing joints use the root's heading
//     (motion::headingAngle of the root rotation).
//   * Blend window of W frames: output frame k of the window (k = 0..W-1) mixes clip i's frame
//     (len_i - W + k) and clip i+1's frame k with weight w = smoothstep((k + 1) / (W + 1)) for clip i+1:
//     every local rotation (the root's included) is slerped (shortest path) and the root height lerped;
//     the root's XZ is not lerped (that would bulge the path when one clip walks and the other stands)
//     but integrated from blended per-frame steps, lerp(step_i, step_i+1, w), starting at the frame
//     before the window. Clip i+1 after the window is translated (XZ) to continue from there. Every
//     root step of the window therefore lies between the two clips' own steps.
//   * Feet (Blend/Inbetween fallback): see FootPlanter.h. A foot is "in contact" in a window frame when its
//     ankle is in contact (FeatureCodec's contact flag) in both clips there; outside windows each clip's own
//     flag counts. Every contact run that touches a window is held at its first frame's ankle position, the
//     leg solved with two-bone IK, and eased back to the unplanted motion over 4 frames after the run.
//     Skeletons without the codec's foot joints render without planting (a note says so).
//   * Inbetween with a valid `generated` (W frames, same skeleton): its frames replace the window as they are.
#include <string>
#include <vector>

#include "engine/motion/Skeleton.h"
#include "engine/timeline/Clip.h"
#include "engine/timeline/RenderedTrack.h"
#include "engine/timeline/Transition.h"

namespace momask::timeline {

struct RenderOptions {
    bool plantFeet = true;    // false: windows are plain crossfades (for comparisons)
    int easeFrames = 4;       // frames over which a planted foot returns to the motion after its contact
};

class Timeline {
public:
    explicit Timeline(float fps = 30.0f);   // momask::Error unless fps is positive and finite

    float fps() const { return fps_; }
    // Changes the render fps (clips keep their own motions); clears every generated window.
    void setFps(float fps);

    int clipCount() const { return static_cast<int>(clips_.size()); }
    bool empty() const { return clips_.empty(); }
    const std::vector<Clip>& clips() const { return clips_; }
    const Clip& clip(int index) const;
    const std::vector<Transition>& transitions() const { return transitions_; }
    const Transition& transition(int index) const;   // between clips index and index + 1
    // The shared skeleton (the first clip's); momask::Error on an empty timeline.
    const motion::Skeleton& skeleton() const;
    // -1 when no clip has this id.
    int indexOf(const std::string& id) const;
    // Sum of the trimmed clips' durations minus the blend windows, seconds (what render() would give,
    // before window clamping).
    float durationSeconds() const;

    // Appends / inserts at `index` (0..clipCount()); a new transition `incoming` (default: Blend 0.5 s)
    // joins it to the clip before it (inserting at 0 joins it to the old first clip instead).
    // Assigns an id when clip.id is empty; a trimLast of 0 means the whole motion. Returns the id.
    // Errors: null or empty motion, skeleton differs from the timeline's, id already used, bad trim.
    std::string add(Clip clip, const Transition& incoming = {});
    std::string insert(int index, Clip clip, const Transition& incoming = {});
    void remove(int index);
    // Moves the clip at `from` so that it ends up at index `to` (both 0..clipCount()-1).
    void move(int from, int to);
    // Plays frames [first, last) of the clip's motion; at least 2 frames.
    void trim(int index, int first, int last);
    // Inserts a copy right after `index` (new id, name + " copy", same shared motion); returns the id.
    std::string duplicate(int index);
    void rename(int index, const std::string& name);
    // Validates the window (positive, finite, at most 10 s) and a generated window's skeleton.
    void setTransition(int index, Transition transition);
    // Regenerate / replace: new motion (same skeleton rule), trim reset to the whole motion, settings
    // replaced when given (kept otherwise), generated windows next to it cleared.
    void replaceMotion(int index, std::shared_ptr<const motion::Motion> motion,
                       const std::optional<GenerationSettings>& settings = std::nullopt);

    // The whole track as one motion (see the header comment). An empty timeline gives an empty motion.
    RenderedTrack render(const RenderOptions& options = {}) const;

    // For project files: the counter behind new ids ("clip-N").
    int nextIdNumber() const { return nextId_; }
    void setNextIdNumber(int n) { nextId_ = n; }

private:
    void checkIndex(int index, const char* what) const;
    void checkClip(const Clip& clip, int index, const std::string& ignoreId) const;
    std::string freshId();
    void clearGenerated(int transition);

    float fps_ = 30.0f;
    std::vector<Clip> clips_;
    std::vector<Transition> transitions_;   // [clips - 1]
    int nextId_ = 1;
};

}  // namespace momask::timeline
