#pragma once
// Motions on another humanoid skeleton (a user's BVH takes: CMU, Mixamo, ...) onto our model
// skeleton, for importing local data: our default character is driven by the take through a
// CharacterRig (joint roles by name or rest-pose structure; the take's reference pose is its
// StandingPose; CharacterMapping.h) and the rig's pose is baked into our skeleton's local rotations
// (CharacterBake.h); the root track is scaled by the ratio of the two hip heights, so the result
// has our proportions. Then resampled to `fps`.
// Limits: twist about a bone comes from the two standing poses, which assume similar neutral
// conventions; joints without a counterpart (fingers, extra spine joints) are dropped, and ours
// without one keep their rest rotation relative to their parent; feet are not re-planted.
#include "engine/character/SkinnedMesh.h"
#include "engine/motion/Motion.h"

namespace momask::timeline {

// ourCharacter: the default character (its joints are our skeleton, its bind pose our reference).
// Throws momask::Error when nothing of the take maps to our hips.
motion::Motion retargetToOurSkeleton(const motion::Motion& take, const character::SkinnedMesh& ourCharacter, float fps);

}  // namespace momask::timeline
