#include "engine/timeline/Retarget.h"

#include "engine/motion/Resample.h"
#include "engine/timeline/CharacterBake.h"
#include "engine/timeline/CharacterMapping.h"

namespace momask::timeline {

motion::Motion retargetToOurSkeleton(const motion::Motion& take, const character::SkinnedMesh& ourCharacter, float fps) {
    const character::CharacterRig rig = makeCharacterRig(ourCharacter, take.skeleton(), &ourCharacter);
    const motion::Motion ours = bakeCharacterMotion(ourCharacter, rig, take);
    return std::abs(ours.fps() - fps) < 1e-3f ? ours : motion::resample(ours, fps);
}

}  // namespace momask::timeline
