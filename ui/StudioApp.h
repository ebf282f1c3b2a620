#pragma once
// The MoMask Studio window contents: panels laid out like a DCC tool (viewport centre, prompt and
// decoding progress left, properties right, playback bottom). Owns no long work: generation runs
// on a GenerationJob's worker thread, prompt rewriting on a RewriteJob's, fine-tuning on a
// FineTuneJob's, and every frame only reads their state and progress. The Data menu opens the
// annotation and fine-tune windows; the Model section switches the model generations use.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/rewrite/RewriteJob.h"
#include "engine/generate/GenerationJob.h"
#include "ui/AboutWindow.h"
#include "ui/AnnotationPanel.h"
#include "ui/DecodingProgressPanel.h"
#include "ui/ExamplePromptsWindow.h"
#include "ui/FileMenu.h"
#include "ui/FineTunePanel.h"
#include "ui/MotionTrack.h"
#include "ui/Notifications.h"
#include "ui/Playback.h"
#include "ui/PromptPanel.h"
#include "ui/ShortcutsWindow.h"
#include "ui/StudioSettings.h"
#include "ui/TimelineController.h"
#include "ui/TimelinePanel.h"
#include "ui/ViewportPanel.h"

namespace momask::ui {

struct StudioOptions {
    std::filesystem::path modelDir;   // empty: the shipped default model
    int generationThreads = 0;        // 0: all cores but one (the UI keeps one)
    std::filesystem::path settingsFile;   // remembered layout and options; empty: defaults, nothing saved
};

class StudioApp {
public:
    explicit StudioApp(const StudioOptions& options);   // needs a current GL context and an ImGui context

    // Opens a BVH file; on failure shows a notification and keeps the current motion.
    bool openBvh(const std::string& path);
    // What the Generate button does: starts the prompt panel's request on the worker. False (with a
    // notification) while a generation runs. The result arrives in a later frame().
    bool startGeneration();
    // What the Cancel button does (for a generation, an inpainted range or an in-between alike): the
    // worker stops before its next decoding step and the shown motion and timeline stay as they were.
    void cancelGeneration();
    // What the timeline panel's buttons do: edits go through the undo stack; Regenerate,
    // RegenerateRange (inpainting a range of a clip) and GenerateInbetween start on the generation
    // worker (refused with a notification while a generation runs) and land in a later frame().
    void handleTimelineAction(const TimelineAction& action);
    // What the Rewrite button does: sends the prompt to the rewriting endpoint on a worker; the
    // rewrite (or a notification saying what failed) arrives in a later frame().
    bool startRewrite();
    // Opens a .momask project into the timeline and shows it; errors become notifications.
    bool openProject(const std::string& path);
    // Saves the timeline and the character binding (file, units, joint mapping) to `file`.
    bool saveProject(const std::filesystem::path& file);
    // What File > New does: an empty timeline without a project file.
    void newProject();
    // What Export clip... / Export timeline... do once a .glb or .bvh name is chosen, with the export
    // options (drawExportOptions): the shown clip, or the rendered timeline (then shown). Errors
    // become notifications.
    bool canExportClip() const;
    bool canExportTimeline() const;
    bool exportClip(const std::filesystem::path& file);
    bool exportTimeline(const std::filesystem::path& file);
    // The export options (units, in place, plant feet) as controls in the current ImGui window, and
    // the default model's licence note when it made what is exported (timeline: the rendered timeline).
    void drawExportOptions(bool timeline);
    // The File menu: what its items and shortcuts do, its dialogs and the window title.
    FileMenu& fileMenu() { return fileMenu_; }
    // Files opened and saved, for Open Recent (saved with the settings).
    RecentFiles& recentFiles() { return settings_.recent; }
    TimelineController& timeline() { return timeline_; }
    // Generations use this model directory from the next one on; false (with a notification) while
    // one runs.
    bool useModel(const std::filesystem::path& dir);
    const std::filesystem::path& modelDirectory() const { return modelDir_; }
    AnnotationPanel& annotation() { return annotation_; }
    FineTunePanel& fineTune() { return fineTune_; }
    void showAnnotation(bool shown) { showAnnotation_ = shown; }
    // Selects take i of the annotation panel and plays it (what clicking it in the list does).
    bool showAnnotatedTake(int take);
    void showFineTune(bool shown) { showFineTune_ = shown; }
    // Help > Keyboard shortcuts, Example prompts and About.
    void showShortcuts(bool shown) { showShortcuts_ = shown; }
    void showExamplePrompts(bool shown) { showExamplePrompts_ = shown; }
    void showAbout(bool shown) { showAbout_ = shown; }
    const ExamplePromptsWindow& examplePrompts() const { return examplePrompts_; }
    // The shipped default model generates (what About and the export licence note are about).
    bool usingDefaultModel() const { return !modelDir_.empty() && modelDir_ == shippedModel_; }
    // Writes the remembered layout and options (StudioSettings) now; errors become notifications.
    void saveSettings();
    // One UI frame: input, panels, viewport rendering. dt in seconds.
    void frame(float dt, double now);

    Playback& playback() { return playback_; }
    Notifications& notifications() { return notifications_; }
    ViewportPanel& viewport() { return viewport_; }
    PromptSettings& promptSettings() { return promptPanel_.settings(); }
    const generate::GenerationJob& generation() const { return job_; }
    // The job's state as this frame's poll saw it (its result, if any, is already shown).
    generate::JobState generationState() const { return seenState_; }
    const DecodingProgressPanel& decodingProgress() const { return progressPanel_; }
    bool hasMotion() const { return track_.has_value(); }
    // Something on screen changes without input: a motion plays, or a generation, rewrite or
    // fine-tune runs (its progress shows). Otherwise a frame is needed only after input.
    bool animating() const;

private:
    void handleShortcuts();
    void drawMenu();
    void drawHelpMenu();
    void drawHelpWindows();
    void drawFirstRunHint();
    bool defaultModelMade(bool timeline) const;
    void drawLeftPanel();
    void drawRightPanel();
    void drawBottomPanel();
    void drawViewport();
    void drawGenerationSection();
    void drawVariants();
    void pollGeneration();
    void pollRewrite();
    void showMotion(motion::Motion motion, std::string name);
    void readPanelSize(float PanelSizes::*member, bool height);
    void drawTimeline();
    void drawProjectSection();
    bool exportShown(const std::filesystem::path& file);
    void drawModelSection();
    void drawDataWindows();
    void showAnnotated(AnnotationPanel::Shown shown);
    void showTimelineTrack();

    std::filesystem::path settingsFile_;
    StudioSettings settings_;
    Notifications notifications_;
    std::filesystem::path modelDir_;       // what generations use (the shipped default when not given)
    std::filesystem::path modelsFolder_;   // where fine-tuned models go (beside the settings)
    std::filesystem::path shippedModel_;   // the default model's folder (empty when none is found)
    char modelPath_[1024] = {};
    Playback playback_;
    ViewportPanel viewport_;
    std::optional<MotionTrack> track_;
    std::optional<MotionTrack> restPose_;   // shown while there is no motion (first run)
    std::filesystem::path shownMotionModel_;   // the model that generated the shown clip (empty: not generated)
    std::string motionName_;
    char openPath_[1024] = {};
    generate::GenerationJob job_;
    PromptPanel promptPanel_;
    DecodingProgressPanel progressPanel_;
    generate::JobState seenState_ = generate::JobState::Idle;
    rewrite::RewriteJob rewriteJob_;
    rewrite::RewriteState seenRewrite_ = rewrite::RewriteState::Idle;
    std::vector<generate::GeneratedMotion> variants_;   // of the last generation
    int variant_ = 0;                                   // shown variant
    std::optional<timeline::GenerationSettings> shownSettings_;   // how the shown motion was generated

    TimelineController timeline_;
    TimelinePanel timelinePanel_;
    bool showingTimeline_ = false;   // the viewport plays the rendered timeline (else the shown clip)
    int shownRevision_ = -1;         // timeline revision in the viewport
    bool jobForTimeline_ = false;    // the running job's result goes to the timeline
    PendingTimelineEdit pending_;
    char projectPath_[1024] = {}, exportPath_[1024] = {};
    timeline::ExportOptions exportOptions_;
    bool exportMetres_ = true;

    AnnotationPanel annotation_;
    FineTunePanel fineTune_;
    bool showAnnotation_ = false, showFineTune_ = false;
    FileMenu fileMenu_;

    ShortcutsWindow shortcutsWindow_;
    ExamplePromptsWindow examplePrompts_;
    AboutWindow about_;
    bool showShortcuts_ = false, showExamplePrompts_ = false, showAbout_ = false;
};

}  // namespace momask::ui
