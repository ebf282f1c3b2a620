#pragma once
// The MoMask Studio window contents: panels laid out like a DCC tool (viewport centre, prompt and
// file panel left, properties right, playback/timeline bottom). Owns no long work.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/motion/Motion.h"
#include "render/Framebuffer.h"
#include "render/OrbitCamera.h"
#include "render/SceneRenderer.h"
#include "ui/Notifications.h"
#include "ui/Playback.h"

namespace momask::ui {

class StudioApp {
public:
    StudioApp();   // needs a current GL context and an ImGui context

    // Opens a BVH file; on failure shows a notification and keeps the current motion.
    bool openBvh(const std::string& path);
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
    bool followCharacter_ = false;
    bool showTrail_ = true;
};

}  // namespace momask::ui
