#pragma once
// The MoMask Studio window contents: panels laid out like a DCC tool (viewport centre, prompt and
// file panel left, properties right, playback/timeline bottom). Owns no long work: generation runs
// on a GenerationJob's worker thread, and every frame only reads its state and progress.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/generate/GenerationJob.h"
#include "engine/motion/Motion.h"
#include "render/Framebuffer.h"
#include "render/OrbitCamera.h"
#include "render/SceneRenderer.h"
#include "ui/DecodingProgressPanel.h"
#include "ui/Notifications.h"
#include "ui/Playback.h"
#include "ui/PromptPanel.h"

namespace momask::ui {

struct StudioOptions {
    std::filesystem::path modelDir;   // empty: the shipped default model
    int generationThreads = 0;        // 0: all cores but one (the UI keeps one)
};

class StudioApp {
public:
    explicit StudioApp(const StudioOptions& options);   // needs a current GL context and an ImGui context

    // Opens a BVH file; on failure shows a notification and keeps the current motion.
    bool openBvh(const std::string& path);
    // What the Generate button does: starts the prompt panel's request on the worker. False (with a
    // notification) while a generation runs. The result arrives in a later frame().
    bool startGeneration();
    PromptSettings& promptSettings() { return promptPanel_.settings(); }
    const generate::GenerationJob& generation() const { return job_; }
    // The job's state as this frame's poll saw it (its result, if any, is already shown).
    generate::JobState generationState() const { return seenState_; }
    const DecodingProgressPanel& decodingProgress() const { return progressPanel_; }
    // One UI frame: input, panels, viewport rendering. dt in seconds.
    void frame(float dt, double now);

    Playback& playback() { return playback_; }
    Notifications& notifications() { return notifications_; }
    const render::Framebuffer& viewport() const { return viewportTarget_; }
    bool hasMotion() const { return motion_.has_value(); }
    void frameCharacter();

private:
    void handleShortcuts();
    void drawMenu();
    void drawLeftPanel();
    void drawRightPanel();
    void drawBottomPanel();
    void drawViewport();
    void drawGenerationSection();
    void drawVariants();
    void pollGeneration();
    void showMotion(motion::Motion motion, std::string name);
    void handleViewportMouse();
    render::SceneContent sceneAt(int frame) const;

    std::optional<motion::Motion> motion_;
    std::vector<std::vector<glm::vec3>> positions_;   // [T][J] world cm, cached FK of motion_
    std::string motionName_;
    char openPath_[1024] = {};
    Playback playback_;
    Notifications notifications_;
    render::OrbitCamera camera_;
    render::Framebuffer viewportTarget_;
    std::unique_ptr<render::SceneRenderer> renderer_;
    generate::GenerationJob job_;
    PromptPanel promptPanel_;
    DecodingProgressPanel progressPanel_;
    generate::JobState seenState_ = generate::JobState::Idle;
    std::vector<generate::GeneratedMotion> variants_;   // of the last generation
    int variant_ = 0;                                   // shown variant
    bool followCharacter_ = true;
    bool showTrail_ = true;
};

}  // namespace momask::ui
