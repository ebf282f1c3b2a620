#include "ui/CharacterView.h"

#include <imgui.h>

#include "engine/character/GltfReader.h"
#include "engine/timeline/CharacterMapping.h"

namespace momask::ui {

CharacterView::CharacterView(character::SkinnedMesh defaultCharacter) : default_(std::move(defaultCharacter)) { default_.validate(); }

void CharacterView::loadUser(const std::filesystem::path& file, float centimetresPerUnit, const timeline::JointNameMap& names) {
    character::SkinnedMesh mesh = character::readGltf(file, {centimetresPerUnit});
    user_ = std::move(mesh);
    userFile_ = file;
    userUnits_ = centimetresPerUnit;
    savedNames_ = names;
    name_ = file.filename().string();
    meshChanged_ = true;
    if (std::optional<motion::Skeleton> s = std::move(skeleton_)) {
        skeleton_.reset();
        try {
            attach(*s);
        } catch (...) {
            user_.reset();   // a character our motions cannot drive is not taken
            savedNames_.clear();
            name_ = "default mannequin";
            attach(*s);
            throw;
        }
    }
}

void CharacterView::useDefault() {
    user_.reset();
    savedNames_.clear();
    name_ = "default mannequin";
    meshChanged_ = true;
    if (std::optional<motion::Skeleton> s = std::move(skeleton_)) {
        skeleton_.reset();
        attach(*s);
    }
}

bool CharacterView::takeMeshChanged() {
    const bool changed = meshChanged_;
    meshChanged_ = false;
    return changed;
}

void CharacterView::attach(const motion::Skeleton& skeleton) {
    if (skeleton_ && skeleton_->sameAs(skeleton)) return;
    reference_ = timeline::referencePose(skeleton, &default_);
    skeleton_ = skeleton;
    rig_.reset();
    try {
        rebuild(timeline::characterJointMapping(mesh(), skeleton, savedNames_));
    } catch (const std::exception&) {
        if (savedNames_.empty()) throw;
        savedNames_.clear();   // a saved mapping that does not fit this skeleton: guess instead
        rebuild(timeline::characterJointMapping(mesh(), skeleton));
    }
}

std::optional<timeline::CharacterBinding> CharacterView::binding() const {
    if (!user_) return std::nullopt;
    timeline::CharacterBinding b;
    b.file = userFile_;
    b.centimetresPerUnit = userUnits_;
    if (rig_ && skeleton_) b.jointMap = timeline::jointNameMap(*user_, *skeleton_, rig_->sourceOf());
    return b;
}

void CharacterView::rebuild(std::vector<int> sourceOf) {
    character::CharacterRig rig(mesh(), *skeleton_, reference_, std::move(sourceOf));   // may throw: the old rig stays
    rig_ = std::move(rig);
}

std::vector<glm::mat4> CharacterView::skinning(const motion::GlobalPose& pose) const {
    return rig_ ? rig_->skinning(pose) : std::vector<glm::mat4>{};
}

int CharacterView::mappedJoints() const {
    if (!rig_) return 0;
    int n = 0;
    for (int m : rig_->sourceOf()) n += m >= 0;
    return n;
}

bool CharacterView::drawMappingEditor(std::string& error) {
    if (!rig_ || !skeleton_) {
        ImGui::TextDisabled("No motion to map to yet");
        return true;
    }
    const character::SkinnedMesh& m = mesh();
    std::vector<int> sourceOf = rig_->sourceOf();
    bool edited = false;
    for (int j = 0; j < m.jointCount(); ++j) {
        const int current = sourceOf[j];
        ImGui::PushID(j);
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
        if (ImGui::BeginCombo(m.jointNames[j].c_str(), current >= 0 ? skeleton_->joint(current).name.c_str() : "(follows parent)")) {
            if (ImGui::Selectable("(follows parent)", current < 0)) sourceOf[j] = -1, edited = true;
            for (int s = 0; s < skeleton_->jointCount(); ++s)
                if (ImGui::Selectable(skeleton_->joint(s).name.c_str(), current == s)) sourceOf[j] = s, edited = true;
            ImGui::EndCombo();
        }
        ImGui::PopID();
    }
    if (!edited) return true;
    try {
        rebuild(sourceOf);
        return true;
    } catch (const std::exception& e) {
        error = e.what();
        return false;
    }
}

}  // namespace momask::ui
