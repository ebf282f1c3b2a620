#include "ui/ViewportPanel.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "engine/character/GltfReader.h"
#include "engine/util/AssetPaths.h"
#include "render/Gl.h"

namespace momask::ui {
namespace {
constexpr float kSideBySide = 90.0f;   // cm between the character and the stick figure

// Mesa's software rasterisers (and the old swrast), by the GL_RENDERER string they report.
bool isSoftwareRenderer(const std::string& name) {
    for (const char* software : {"llvmpipe", "softpipe", "Software Rasterizer", "SWR"})
        if (name.find(software) != std::string::npos) return true;
    return false;
}
}

ViewportPanel::ViewportPanel(Notifications& notifications)
    : notifications_(notifications), renderer_(std::make_unique<render::SceneRenderer>()) {
    const GLubyte* name = glGetString(GL_RENDERER);
    rendererName_ = name ? reinterpret_cast<const char*>(name) : "unknown";
    softwareRenderer_ = isSoftwareRenderer(rendererName_);
    if (softwareRenderer_) options_.resolution = 0.5f;
    try {
        character_ = std::make_unique<CharacterView>(character::readGltf(findAsset("characters/default.glb")));
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, std::string("No default character: ") + e.what());
        options_.sideBySide = false;
    }
}

void ViewportPanel::setTrack(const MotionTrack* track) {
    track_ = track;
    if (!track_ || !character_) return;
    try {
        character_->attach(track_->motion().skeleton());
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, character_->name() + " cannot follow this skeleton: " + e.what());
    }
}

void ViewportPanel::frameCharacter(int frame) {
    if (!track_ || track_->frameCount() == 0) return;
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& p : track_->pose(frame).positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    lo.y = std::min(lo.y, 0.0f);
    hi.y += 0.2f * (hi.y - lo.y);   // the head (and a user character's proportions) reach above the top joint
    camera_.frame(lo, hi);
    if (character_ && options_.sideBySide && options_.figure && options_.character) camera_.distance *= 1.35f;
}

render::SceneContent ViewportPanel::sceneAt(int frame) const {
    render::SceneContent scene;
    if (!track_ || track_->frameCount() == 0) return scene;
    const motion::GlobalPose& pose = track_->pose(frame);
    const glm::vec3 root = pose.positions[0];
    const bool drawCharacter = character_ && options_.character;
    if (drawCharacter) scene.characterSkinning = character_->skinning(pose);
    scene.shadows.push_back({root, 40.0f});

    if (options_.figure) {
        render::StickPose figure;
        figure.positions = pose.positions;
        for (int j = 0; j < track_->motion().jointCount(); ++j) figure.parents.push_back(track_->motion().skeleton().parent(j));
        const bool beside = drawCharacter && options_.sideBySide;
        figure.onTop = drawCharacter && !beside;
        if (beside) {
            const glm::mat4 view = camera_.view();
            const glm::vec3 right = glm::normalize(glm::vec3(view[0][0], 0.0f, view[2][0]));
            glm::vec3 shift = right * kSideBySide;
            if (options_.centreFigure) shift += glm::vec3(camera_.target.x - root.x, 0.0f, camera_.target.z - root.z);
            for (glm::vec3& p : figure.positions) p += shift;
            scene.shadows.push_back({root + shift, 30.0f});
        }
        scene.figures.push_back(std::move(figure));
    }
    if (options_.trail) scene.trail = track_->rootTrail();
    if (options_.contacts) scene.contactMarks = track_->contacts(frame);
    return scene;
}

void ViewportPanel::handleMouse() {
    const ImGuiIO& io = ImGui::GetIO();
    if (!ImGui::IsItemHovered()) return;
    const float h = std::max(1.0f, ImGui::GetItemRectSize().y);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) camera_.orbit(-io.MouseDelta.x * 0.01f, io.MouseDelta.y * 0.01f);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle) || ImGui::IsMouseDragging(ImGuiMouseButton_Right))
        camera_.pan(io.MouseDelta.x / h, io.MouseDelta.y / h);
    if (io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel > 0 ? 0.9f : 1.0f / 0.9f);
}

void ViewportPanel::draw(int frame) {
    if (character_ && character_->takeMeshChanged()) {
        try {
            renderer_->setCharacter(character_->mesh());
        } catch (const std::exception& e) {
            notifications_.push(Notifications::Kind::Error, e.what());
        }
    }
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float scale = ImGui::GetIO().DisplayFramebufferScale.x * std::clamp(options_.resolution, 0.1f, 1.0f);
    target_.resize(static_cast<int>(avail.x * scale), static_cast<int>(avail.y * scale));
    if (options_.follow && track_ && track_->frameCount() > 0) {
        const glm::vec3 root = track_->pose(frame).positions[0];
        camera_.target = glm::vec3(root.x, camera_.target.y, root.z);
    }
    renderer_->render(target_, camera_, sceneAt(frame));
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(target_.colorTexture())), avail, ImVec2(0, 1), ImVec2(1, 0));
    handleMouse();
}

bool ViewportPanel::loadCharacter(const std::string& path, float centimetresPerUnit, const timeline::JointNameMap& names) {
    if (!character_) return false;
    try {
        if (path.empty()) character_->useDefault();
        else character_->loadUser(path, centimetresPerUnit, names);
        characterUnits_ = centimetresPerUnit;
        std::snprintf(characterPath_, sizeof characterPath_, "%s", path.c_str());
        char text[256];
        if (track_)
            std::snprintf(text, sizeof text, "%s: %d of %d joints follow the motion", character_->name().c_str(),
                          character_->mappedJoints(), character_->mesh().jointCount());
        else
            std::snprintf(text, sizeof text, "%s: %d joints; it follows the next motion", character_->name().c_str(),
                          character_->mesh().jointCount());
        notifications_.push(Notifications::Kind::Info, text);
        return true;
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, e.what());
        return false;
    }
}

void ViewportPanel::drawProperties() {
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::Checkbox("Character", &options_.character);
        ImGui::SameLine();
        ImGui::Checkbox("Stick figure", &options_.figure);
        ImGui::Checkbox("Side by side", &options_.sideBySide);
        ImGui::SameLine();
        ImGui::BeginDisabled(!options_.sideBySide);
        ImGui::Checkbox("Keep centred", &options_.centreFigure);
        ImGui::EndDisabled();
        ImGui::Checkbox("Follow character", &options_.follow);
        ImGui::Checkbox("Root trail", &options_.trail);
        ImGui::SameLine();
        ImGui::Checkbox("Foot contacts", &options_.contacts);
        const bool half = options_.resolution < 1.0f;
        ImGui::SetNextItemWidth(110);
        if (ImGui::BeginCombo("Resolution", half ? "Half" : "Full")) {
            if (ImGui::Selectable("Full", !half)) options_.resolution = 1.0f;
            if (ImGui::Selectable("Half", half)) options_.resolution = 0.5f;
            ImGui::EndCombo();
        }
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("Viewport pixels per screen pixel. Half draws a quarter of the pixels: on a software\n"
                              "renderer each pixel costs CPU time the model could use.");
        if (softwareRenderer_) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
            ImGui::TextWrapped("Software OpenGL (%s): half resolution by default", rendererName_.substr(0, rendererName_.find(" (")).c_str());
            ImGui::PopStyleColor();
        }
    }
    if (!character_ || !ImGui::CollapsingHeader("Character", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::TextWrapped("%s: %d joints, %d of them mapped", character_->name().c_str(), character_->mesh().jointCount(),
                       character_->mappedJoints());
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##character", ".glb or .gltf file", characterPath_, sizeof characterPath_);
    ImGui::SetNextItemWidth(110);
    ImGui::InputFloat("cm per unit", &characterUnits_, 0, 0, "%.3g");
    characterUnits_ = std::max(characterUnits_, 1e-3f);
    if (ImGui::Button("Load character")) loadCharacter(characterPath_, characterUnits_);
    ImGui::SameLine();
    if (ImGui::Button("Default")) loadCharacter("", characterUnits_);
    if (ImGui::TreeNode("Joint mapping")) {
        std::string error;
        if (!character_->drawMappingEditor(error)) notifications_.push(Notifications::Kind::Error, error);
        ImGui::TreePop();
    }
}

}  // namespace momask::ui
