#pragma once
// Which joint of a skeleton plays which part of a human body: the 21 roles of our model skeleton
// (the Bandai Namco layout). Used to drive a user's character from our motions by joint mapping.
//
// guessBodyRoles tries the joint names first (case, separators, "mixamorig:"-style prefixes, side
// markers such as L / Left / _l and synonyms such as UpLeg / Thigh, ForeArm, Clavicle, ToeBase
// are understood) and accepts them when they name the hips, both upper legs, both upper arms and
// the head. Otherwise it reads the rest pose: the hips are the first joint with three or more
// child branches, the two branches reaching lowest are the legs (left = larger x), the one
// reaching highest is the spine, which climbs to the next three-way branch (the chest: neck and
// arms). Limb chains follow the child with the largest subtree. The rest pose must stand upright
// (Y up) and face ±Z; facing -Z swaps left and right.
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace momask::character {

enum class BodyRole {
    Hips, Spine, Chest, Neck, Head,
    ShoulderL, UpperArmL, LowerArmL, HandL,
    ShoulderR, UpperArmR, LowerArmR, HandR,
    UpperLegL, LowerLegL, FootL, ToesL,
    UpperLegR, LowerLegR, FootR, ToesR,
};
constexpr int kBodyRoleCount = 21;
const char* bodyRoleName(BodyRole role);

using BodyRoleMap = std::array<int, kBodyRoleCount>;   // [role] -> joint index, -1 when none

struct BodyRoleGuess {
    BodyRoleMap roles;
    bool fromNames = false;   // false: from the rest pose's structure
};

// names, parents: [J] (parents first, -1 roots); restPositions: [J] world positions of the rest pose.
BodyRoleGuess guessBodyRoles(const std::vector<std::string>& names, const std::vector<int>& parents,
                             const std::vector<glm::vec3>& restPositions);

// For each joint of `target`, the joint of `source` with the same role; -1 for joints without one.
std::vector<int> mapJointsByRole(const BodyRoleMap& target, int targetJoints, const BodyRoleMap& source);

}  // namespace momask::character
