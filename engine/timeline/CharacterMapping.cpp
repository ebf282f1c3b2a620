#include "engine/timeline/CharacterMapping.h"

#include "engine/character/BodyRoles.h"
#include "engine/character/StandingPose.h"
#include "engine/util/Error.h"

namespace momask::timeline {

std::vector<int> characterJointMapping(const character::SkinnedMesh& mesh, const motion::Skeleton& skeleton, const JointNameMap& names) {
    if (names.empty()) {
        std::vector<glm::vec3> rest;
        for (const glm::mat4& w : character::restWorld(mesh)) rest.push_back(glm::vec3(w[3]));
        const character::BodyRoleGuess guess = character::guessBodyRoles(mesh.jointNames, mesh.jointParents, rest);
        return character::mapJointsByRole(guess.roles, mesh.jointCount(), character::skeletonRoles(skeleton));
    }
    std::vector<int> sourceOf(mesh.jointCount(), -1);
    for (const auto& [from, to] : names) {
        const int c = mesh.findJoint(from);
        if (c < 0) throw Error("character joint map: the character has no joint '" + from + "'");
        const int s = skeleton.find(to);
        if (s < 0) throw Error("character joint map: '" + from + "' maps to '" + to + "', which the skeleton does not have");
        sourceOf[c] = s;
    }
    return sourceOf;
}

JointNameMap jointNameMap(const character::SkinnedMesh& mesh, const motion::Skeleton& skeleton, const std::vector<int>& sourceOf) {
    JointNameMap names;
    for (size_t c = 0; c < sourceOf.size() && c < mesh.jointNames.size(); ++c)
        if (sourceOf[c] >= 0 && sourceOf[c] < skeleton.jointCount()) names[mesh.jointNames[c]] = skeleton.joint(sourceOf[c]).name;
    return names;
}

bool sameJointLayout(const character::SkinnedMesh& mesh, const motion::Skeleton& skeleton) {
    if (mesh.jointCount() != skeleton.jointCount()) return false;
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (mesh.jointNames[j] != skeleton.joint(j).name || mesh.jointParents[j] != skeleton.parent(j)) return false;
    return true;
}

std::vector<glm::quat> referencePose(const motion::Skeleton& skeleton, const character::SkinnedMesh* defaultCharacter) {
    if (defaultCharacter && sameJointLayout(*defaultCharacter, skeleton)) {
        std::vector<glm::quat> r;
        for (const glm::mat4& local : defaultCharacter->restLocal) r.push_back(glm::normalize(glm::quat_cast(glm::mat3(local))));
        return r;
    }
    return character::standingPose(skeleton, character::skeletonRoles(skeleton));
}

character::CharacterRig makeCharacterRig(const character::SkinnedMesh& mesh, const motion::Skeleton& skeleton,
                                         const character::SkinnedMesh* defaultCharacter, const JointNameMap& names) {
    return character::CharacterRig(mesh, skeleton, referencePose(skeleton, defaultCharacter), characterJointMapping(mesh, skeleton, names));
}

}  // namespace momask::timeline
