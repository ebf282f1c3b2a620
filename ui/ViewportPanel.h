#pragma once
// The 3D viewport: the skinned character and a synchronized stick figure (overlaid, or side by
// side and optionally kept centred like the paper's annotation tool, Fig. 7), the floor grid, a
// blob shadow, the root trail and foot-contact marks; orbit / pan / zoom and follow-character.
// Also the properties of the character (load a user's glTF, the joint mapping).
#include <memory>
#include <string>

#include "render/Framebuffer.h"
#include "render/OrbitCamera.h"
#include "render/SceneRenderer.h"
#include "ui/CharacterView.h"
#include "ui/MotionTrack.h"
#include "ui/Notifications.h"
#include "ui/ViewOptions.h"

namespace momask::ui {

class ViewportPanel {
public:
    // Needs a current GL context. Loads the default character; if that fails the viewport shows the
    // stick figure only and `notifications` says why.
    explicit ViewportPanel(Notifications& notifications);

    // The motion shown (null: none); the panel keeps the pointer until the next call.
    void setTrack(const MotionTrack* track);
    // Renders the scene at `frame` into the current ImGui window's content region and handles the mouse.
    void draw(int frame);
    void frameCharacter(int frame);

    ViewOptions& options() { return options_; }
    // The drawn character (null when even the default one could not be loaded).
    const CharacterView* character() const { return character_.get(); }
    const render::Framebuffer& target() const { return target_; }
    // A user's character file (empty path: back to the default mannequin); errors become notifications.
    bool loadCharacter(const std::string& path, float centimetresPerUnit, const timeline::JointNameMap& names = {});
    // The "Character" and "View" sections of the properties panel.
    void drawProperties();

private:
    render::SceneContent sceneAt(int frame) const;
    void handleMouse();

    Notifications& notifications_;
    ViewOptions options_;
    const MotionTrack* track_ = nullptr;
    render::OrbitCamera camera_;
    render::Framebuffer target_;
    std::unique_ptr<render::SceneRenderer> renderer_;
    std::unique_ptr<CharacterView> character_;
    char characterPath_[1024] = {};
    float characterUnits_ = 100.0f;   // cm per file unit
    std::string rendererName_;        // GL_RENDERER
    bool softwareRenderer_ = false;    // llvmpipe, softpipe, swrast: pixels cost CPU time
};

}  // namespace momask::ui
