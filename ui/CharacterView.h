#pragma once
// The character in the viewport and how our motions drive it: the default mannequin
// (assets/characters/default.glb, built by `momask character build`) or a user's .glb/.gltf, a
// joint mapping from the character to the motion's skeleton (guessed by body roles, editable
// joint by joint), and the CharacterRig that turns a motion pose into skinning matrices.
//
// Mapping and reference pose as everywhere else (timeline/CharacterMapping.h): the reference is the
// default character's bind pose when the motion uses its skeleton (our models' motions and the
// Bandai Namco data), so the default character reproduces motions exactly; otherwise StandingPose.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/character/CharacterRig.h"
#include "engine/character/SkinnedMesh.h"
#include "engine/timeline/CharacterMapping.h"
#include "engine/timeline/Project.h"
#include "engine/motion/Skeleton.h"

namespace momask::ui {

class CharacterView {
public:
    explicit CharacterView(character::SkinnedMesh defaultCharacter);

    // Loads a user's character (lengths in the file times centimetresPerUnit) with a saved joint
    // mapping (empty: guessed); throws momask::Error naming the file and keeps the current character.
    void loadUser(const std::filesystem::path& file, float centimetresPerUnit, const timeline::JointNameMap& names = {});
    // What a project saves about a user's character (none for the default mannequin).
    std::optional<timeline::CharacterBinding> binding() const;
    void useDefault();

    const character::SkinnedMesh& mesh() const { return user_ ? *user_ : default_; }
    const std::string& name() const { return name_; }
    // True once after the drawn mesh changed (the renderer re-uploads it).
    bool takeMeshChanged();

    // Guesses the mapping and builds the rig for motions on `skeleton` (a no-op for the same
    // skeleton). Throws momask::Error when nothing maps to the skeleton's root.
    void attach(const motion::Skeleton& skeleton);
    // The rig for the attached skeleton (null when not attached or nothing maps).
    const character::CharacterRig* rig() const { return rig_ ? &*rig_ : nullptr; }
    // [J] skinning matrices for a pose of the attached skeleton; empty when not attached.
    std::vector<glm::mat4> skinning(const motion::GlobalPose& pose) const;
    // Character joints that follow a joint of the motion.
    int mappedJoints() const;

    // ImGui editor of the mapping (one combo per character joint), in the current window.
    // Returns false and sets `error` when an edit could not be applied (the previous rig stays).
    bool drawMappingEditor(std::string& error);

private:
    void rebuild(std::vector<int> sourceOf);

    character::SkinnedMesh default_;
    std::optional<character::SkinnedMesh> user_;
    std::filesystem::path userFile_;
    float userUnits_ = 100.0f;
    timeline::JointNameMap savedNames_;          // the mapping to apply at the next attach
    std::string name_ = "default mannequin";
    bool meshChanged_ = true;
    std::optional<motion::Skeleton> skeleton_;   // attached
    std::optional<character::CharacterRig> rig_;
    std::vector<glm::quat> reference_;           // of the attached skeleton
};

}  // namespace momask::ui
