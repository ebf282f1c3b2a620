#include "engine/character/CharacterRig.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/motion/Rotation.h"
#include "engine/util/Error.h"

namespace momask::character {
namespace {

// Height of the first joint above the lowest joint.
float heightAboveLowest(const std::vector<glm::vec3>& positions, int joint) {
    float lowest = positions[joint].y;
    for (const glm::vec3& p : positions) lowest = std::min(lowest, p.y);
    return positions[joint].y - lowest;
}

}  // namespace

CharacterRig::CharacterRig(const SkinnedMesh& character, const motion::Skeleton& source,
                           const std::vector<glm::quat>& sourceReference, std::vector<int> sourceOf)
    : parents_(character.jointParents), sourceOf_(std::move(sourceOf)), inverseBind_(character.inverseBind) {
    const int joints = character.jointCount();
    if (static_cast<int>(sourceOf_.size()) != joints)
        throw Error("character rig: the joint mapping has " + std::to_string(sourceOf_.size()) + " entries for " +
                    std::to_string(joints) + " character joints");
    if (static_cast<int>(sourceReference.size()) != source.jointCount())
        throw Error("character rig: the reference pose has " + std::to_string(sourceReference.size()) + " rotations for " +
                    std::to_string(source.jointCount()) + " source joints");
    for (int& m : sourceOf_)
        if (m >= source.jointCount()) m = -1;
    const auto root = std::find(sourceOf_.begin(), sourceOf_.end(), sourceRoot_);
    if (root == sourceOf_.end())
        throw Error("character rig: no character joint is mapped to the source root '" + source.joint(0).name + "'");
    rootJoint_ = static_cast<int>(root - sourceOf_.begin());

    motion::Motion reference(source, 1, 30.0f);
    for (int j = 0; j < source.jointCount(); ++j) reference.localRotation(0, j) = sourceReference[j];
    const motion::GlobalPose ref = motion::forwardKinematics(reference, 0);

    const std::vector<glm::mat4> world = restWorld(character);
    std::vector<glm::vec3> rawPosition(joints);
    restRotation_.resize(joints);
    restScale_.resize(joints);
    for (int j = 0; j < joints; ++j) {
        const glm::mat3 m(world[j]);
        restScale_[j] = glm::length(m[0]);
        restRotation_[j] = glm::normalize(glm::quat_cast(m * (1.0f / std::max(restScale_[j], 1e-12f))));
        rawPosition[j] = glm::vec3(world[j][3]);
    }
    const float characterHeight = heightAboveLowest(rawPosition, rootJoint_), sourceHeight = heightAboveLowest(ref.positions, 0);
    scale_ = characterHeight > 1e-6f && sourceHeight > 1e-6f ? sourceHeight / characterHeight : 1.0f;
    restPosition_.resize(joints);
    for (int j = 0; j < joints; ++j) restPosition_[j] = rawPosition[j] * scale_;

    // A[j], parents first: the parent's alignment, then this bone (or the two most different bones
    // of a branching joint such as the hips) turned onto the source's reference bones.
    align_.assign(joints, glm::quat(1, 0, 0, 0));
    referenceInverse_.assign(joints, glm::quat(1, 0, 0, 0));
    for (int j = 0; j < joints; ++j) {
        const glm::quat inherited = parents_[j] >= 0 ? align_[parents_[j]] : glm::quat(1, 0, 0, 0);
        align_[j] = inherited;
        const int m = sourceOf_[j];
        if (m < 0) continue;
        referenceInverse_[j] = glm::inverse(ref.orientations[m]);
        std::vector<glm::vec3> mine, theirs;
        for (int c = j + 1; c < joints; ++c) {
            if (parents_[c] != j || sourceOf_[c] < 0) continue;
            const glm::vec3 dc = inherited * (restPosition_[c] - restPosition_[j]), ds = ref.positions[sourceOf_[c]] - ref.positions[m];
            if (glm::length(dc) < 1e-6f || glm::length(ds) < 1e-6f) continue;
            mine.push_back(glm::normalize(dc));
            theirs.push_back(glm::normalize(ds));
        }
        if (mine.size() == 1) {
            align_[j] = glm::normalize(motion::quatBetween(mine[0], theirs[0]) * inherited);
        } else if (mine.size() > 1) {
            size_t a = 0, b = 1;
            float best = -1.0f;
            for (size_t p = 0; p < theirs.size(); ++p)
                for (size_t q = p + 1; q < theirs.size(); ++q)
                    if (const float s = glm::length(glm::cross(theirs[p], theirs[q])); s > best) best = s, a = p, b = q;
            align_[j] = glm::normalize(motion::quatBetweenFrames(mine[a], mine[b], theirs[a], theirs[b]) * inherited);
        }
    }
}

CharacterRig::Posed CharacterRig::pose(const motion::GlobalPose& source) const {
    const int joints = static_cast<int>(parents_.size());
    Posed out{std::vector<glm::quat>(joints), std::vector<glm::vec3>(joints)};
    const glm::vec3 shift = source.positions[sourceRoot_] - restPosition_[rootJoint_];
    for (int j = 0; j < joints; ++j) {
        const int p = parents_[j], m = sourceOf_[j];
        if (m >= 0 && m < static_cast<int>(source.orientations.size()))
            out.rotation[j] = glm::normalize(source.orientations[m] * referenceInverse_[j] * align_[j] * restRotation_[j]);
        else
            out.rotation[j] = p >= 0 ? glm::normalize(out.rotation[p] * glm::inverse(restRotation_[p]) * restRotation_[j]) : restRotation_[j];
        if (j == rootJoint_) out.position[j] = source.positions[sourceRoot_];
        else if (p < 0) out.position[j] = restPosition_[j] + shift;
        else out.position[j] = out.position[p] + out.rotation[p] * glm::inverse(restRotation_[p]) * (restPosition_[j] - restPosition_[p]);
    }
    return out;
}

std::vector<glm::mat4> CharacterRig::jointWorld(const motion::GlobalPose& source) const {
    const Posed posed = pose(source);
    std::vector<glm::mat4> world(parents_.size());
    for (size_t j = 0; j < world.size(); ++j)
        world[j] = glm::translate(glm::mat4(1.0f), posed.position[j]) * glm::mat4_cast(posed.rotation[j]) *
                   glm::scale(glm::mat4(1.0f), glm::vec3(restScale_[j] * scale_));
    return world;
}

std::vector<glm::mat4> CharacterRig::skinning(const motion::GlobalPose& source) const {
    std::vector<glm::mat4> s = jointWorld(source);
    for (size_t j = 0; j < s.size(); ++j) s[j] = s[j] * inverseBind_[j];
    return s;
}

std::vector<glm::vec3> CharacterRig::jointPositions(const motion::GlobalPose& source) const { return pose(source).position; }

}  // namespace momask::character
