#pragma once
// The default-style mannequin built around the Bandai-like test skeleton in its standing pose: the
// character most character, glTF, rig and export tests draw, skin and write.
#include "engine/SyntheticMotion.h"
#include "engine/character/CharacterBuilder.h"

namespace momask::test {

inline character::SkinnedMesh bandaiMannequin() {
    const SyntheticCharacter c = bandaiLikeCharacter();
    return character::buildCharacter(c.skeleton, c.standingPose);
}

}  // namespace momask::test
