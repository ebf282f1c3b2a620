#pragma once
// Baking a motion on our skeleton onto a user character's own joints, for glTF export.
//
// For each frame, CharacterRig::jointWorld gives the character's joint world transforms (cm, at the
// rig's scale); the baked motion has the character's joints (names, parents; offsets = the translation
// of restLocal, character units) with local rotation R_j = R_parent^-1 * R_j (world rotations with the
// rest transforms' uniform scale removed) and the root track = joint 0's world position / rig.scale()
// (character units). writeGlb(character, ..., baked) then reproduces the rig's pose on the character at
// its own size. The character must have one root joint (joint 0), as motion::Skeleton requires.
#include "engine/character/CharacterRig.h"
#include "engine/character/SkinnedMesh.h"
#include "engine/motion/Motion.h"

namespace momask::timeline {

// momask::Error when the character has several root joints or the rig has another joint count.
motion::Motion bakeCharacterMotion(const character::SkinnedMesh& character, const character::CharacterRig& rig,
                                   const motion::Motion& motion);

}  // namespace momask::timeline
