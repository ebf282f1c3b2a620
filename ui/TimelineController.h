#pragma once
// The app's timeline: the undo stack of edits, the rendered track, the project file (open / save /
// autosave / recovery) and export. TimelinePanel asks, this applies: every edit goes through the
// undo stack; edits that need the model become GenerationTasks for the worker, and their results
// come back through finish() (matched by clip id, so edits made meanwhile are respected).
#include <filesystem>
#include <optional>
#include <string>

#include "engine/generate/GenerationJob.h"
#include "engine/timeline/Export.h"
#include "engine/timeline/Project.h"
#include "engine/timeline/RenderedTrack.h"
#include "engine/timeline/UndoStack.h"
#include "ui/Notifications.h"
#include "ui/PromptPanel.h"
#include "ui/TimelinePanel.h"

namespace momask::ui {

// What a running job will do to the timeline when it finishes.
struct PendingTimelineEdit {
    TimelineAction::Kind kind = TimelineAction::Kind::None;   // Regenerate, RegenerateRange or GenerateInbetween
    std::string clipId, nextClipId;                           // the clip (and for a transition the next one)
    std::optional<timeline::GenerationSettings> settings;     // of a regenerated clip
    std::optional<std::string> transitionPrompt;
};

class TimelineController {
public:
    // autosaveDir: where an unsaved timeline is autosaved (empty: no autosave, no recovery).
    TimelineController(Notifications& notifications, std::filesystem::path autosaveDir);

    const timeline::Timeline& timeline() const { return undo_.current(); }
    const timeline::RenderedTrack* rendered() const { return rendered_ ? &*rendered_ : nullptr; }
    // Bumped whenever the timeline (and so its rendered track) changes.
    int revision() const { return revision_; }
    const std::optional<std::filesystem::path>& projectPath() const { return projectPath_; }
    bool modified() const { return undo_.modified(); }

    // Applies an edit (not the model actions). `current`: the motion in the viewport, for AddCurrent.
    // Errors become notifications and change nothing.
    void apply(const TimelineAction& action, const motion::Motion* current, const std::string& currentName,
               const std::optional<timeline::GenerationSettings>& currentSettings);
    // The worker task for Regenerate / RegenerateRange / GenerateInbetween (with `knobs`' seed,
    // steps and guidance); empty for other actions or when the request is invalid (notified).
    generate::GenerationTask taskFor(const TimelineAction& action, const PromptSettings& knobs, PendingTimelineEdit& pending);
    void finish(const PendingTimelineEdit& pending, generate::GenerationResult result);

    void undo();
    void redo();
    std::string undoLabel() const { return undo_.undoLabel(); }
    std::string redoLabel() const { return undo_.redoLabel(); }

    // `character`: the project's character binding (relative paths resolved against the project's folder).
    bool open(const std::filesystem::path& file, std::optional<timeline::CharacterBinding>& character);
    bool save(const std::filesystem::path& file, const std::optional<timeline::CharacterBinding>& character);
    void clear();
    // Exports `motion` (the rendered track or one clip): .bvh, or .glb with `mesh` (rig: null when
    // the mesh has the motion's joints).
    bool exportMotion(const motion::Motion& motion, const std::filesystem::path& file, const timeline::ExportOptions& options,
                      const character::SkinnedMesh& mesh, const character::CharacterRig* rig);
    // Writes the autosave when the timeline changed and `now - last autosave` >= 30 s (seconds).
    void autosaveIfDue(double now);
    // At startup: loads the unsaved timeline of a previous session from its autosave, if any.
    void recoverAutosave();

private:
    void edit(const std::string& label, const std::function<void(timeline::Timeline&)>& change);
    void changed();
    std::filesystem::path autosaveFile() const;

    Notifications& notifications_;
    std::filesystem::path autosaveDir_;
    timeline::UndoStack undo_;
    std::optional<timeline::RenderedTrack> rendered_;
    std::optional<std::filesystem::path> projectPath_;
    int revision_ = 0, autosavedRevision_ = 0;
    double lastAutosave_ = 0.0;
};

}  // namespace momask::ui
