#pragma once
// Setting up a CharacterRig for a character and our skeleton, the same way everywhere (the app's
// character view, the export command): the joint mapping and the source's reference pose.
//
//   mapping:   by the saved name map (Project's CharacterBinding::jointMap: character joint name ->
//              skeleton joint name) when it is non-empty, else guessed: guessBodyRoles on the character
//              (names, else rest-pose structure) + skeletonRoles on ours + mapJointsByRole.
//   reference: the default character's bind rotations when the skeleton has the default character's
//              joint names and parents (our model skeleton), else character::standingPose of the skeleton.
#include <map>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "engine/character/CharacterRig.h"
#include "engine/character/SkinnedMesh.h"
#include "engine/motion/Skeleton.h"

namespace momask::timeline {

using JointNameMap = std::map<std::string, std::string>;   // character joint -> skeleton joint

// [character joints] -> skeleton joint index or -1. A name map naming a joint that either side lacks is an
// error (momask::Error naming it).
std::vector<int> characterJointMapping(const character::SkinnedMesh& character, const motion::Skeleton& skeleton,
                                       const JointNameMap& names = {});
// The name map of a mapping (for saving it in a project).
JointNameMap jointNameMap(const character::SkinnedMesh& character, const motion::Skeleton& skeleton, const std::vector<int>& sourceOf);
// True when the mesh has exactly the skeleton's joint names and parents, in order.
bool sameJointLayout(const character::SkinnedMesh& mesh, const motion::Skeleton& skeleton);
// [skeleton joints] local rotations: see above. defaultCharacter may be null (then always standingPose).
std::vector<glm::quat> referencePose(const motion::Skeleton& skeleton, const character::SkinnedMesh* defaultCharacter);
// CharacterRig(character, skeleton, referencePose(...), characterJointMapping(...)).
character::CharacterRig makeCharacterRig(const character::SkinnedMesh& character, const motion::Skeleton& skeleton,
                                         const character::SkinnedMesh* defaultCharacter, const JointNameMap& names = {});

}  // namespace momask::timeline
