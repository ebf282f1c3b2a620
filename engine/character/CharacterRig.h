#pragma once
// Drives a skinned character from motions on another skeleton (ours), joint by joint.
//
// Setup (once): `sourceOf` maps each character joint to a source joint or -1 (BodyRoles.h guesses
// it; the user may edit it). The source's reference pose is a standing pose of the source skeleton
// (local rotations [Js]; our default character's bind pose). Both rest poses are compared in
// world space: A[j] turns the character's bone (joint -> first mapped child) onto the source's
// reference bone (the hips and chest also align their left-right axis, so a character facing
// elsewhere is turned to face +Z), composed down the hierarchy.
// Per frame, for a source pose with world rotations Gs and root position:
//   mapped j:    Gc[j] = Gs[m] * Gref[m]^-1 * A[j] * Grest[j]        (the source's change from its reference)
//   unmapped j:  Gc[j] = Gc[parent] * Grest[parent]^-1 * Grest[j]   (kept as in the rest pose)
//   positions:   the character keeps its own bone lengths (scaled by `scale`); the joint mapped to
//                the source root follows the source root position; joints above it move with it.
// `scale` (character units -> cm) makes the character's rest hip height equal the source
// reference's, so any-unit characters stand on the same floor. Same skeleton and reference as the
// bind pose (our default character): the pose is reproduced exactly.
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/character/SkinnedMesh.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Skeleton.h"

namespace momask::character {

class CharacterRig {
public:
    // Throws momask::Error when sizes disagree or nothing maps to the source root.
    CharacterRig(const SkinnedMesh& character, const motion::Skeleton& source, const std::vector<glm::quat>& sourceReference,
                 std::vector<int> sourceOf);

    const std::vector<int>& sourceOf() const { return sourceOf_; }
    float scale() const { return scale_; }
    // [Jc] skinning matrices S[j] = world[j] * inverseBind[j] (world cm) for one source pose.
    std::vector<glm::mat4> skinning(const motion::GlobalPose& source) const;
    // [Jc] world positions of the character's joints (cm) for one source pose.
    std::vector<glm::vec3> jointPositions(const motion::GlobalPose& source) const;
    // [Jc] world transforms of the character's joints (cm) for one source pose:
    // translate(position) * rotate(world rotation) * scale(the rest transform's uniform scale * scale()),
    // so skinning()[j] = jointWorld()[j] * inverseBind[j]. Used to bake an animation onto the character.
    std::vector<glm::mat4> jointWorld(const motion::GlobalPose& source) const;

private:
    struct Posed {
        std::vector<glm::quat> rotation;
        std::vector<glm::vec3> position;
    };
    Posed pose(const motion::GlobalPose& source) const;

    std::vector<int> parents_, sourceOf_;
    std::vector<glm::mat4> inverseBind_;
    std::vector<glm::quat> restRotation_, align_, referenceInverse_;   // [Jc] Grest, A, Gref[m]^-1
    std::vector<glm::vec3> restPosition_;                               // [Jc] cm (scaled)
    std::vector<float> restScale_;                                      // [Jc] uniform scale of the rest world transform
    int rootJoint_ = -1, sourceRoot_ = 0;                               // the character joint that follows the source root
    float scale_ = 1.0f;
};

}  // namespace momask::character
