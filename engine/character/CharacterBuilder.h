#pragma once
// The project's own default character: a smooth-skinned mannequin built around a skeleton's bones.
//
// Every bone (joint -> child, joint -> non-zero end site, or a short made-up bone on a leaf joint)
// gets a closed, rounded body part whose size follows the body part named by the joint (torso,
// pelvis, neck, head, clavicle, upper arm, forearm, hand, thigh, shin, foot, toes; thicker torso
// and thighs, flattened hands and feet, an egg-shaped head), plus darker ball joints at the
// shoulders, elbows, wrists, hips, knees and ankles; the left side (+X) is tinted warmer so
// animators see handedness. Sizes are for a human of about 1.6 m and scale with the skeleton's
// extent. Skin weights: inverse distance (power 4) to the bones of the part's joint, its parent and
// children, the 4 largest kept and normalised.
//
// The bind pose is `bindPose` (local rotations, [J], identity when empty) with the skeleton's
// offsets and the root at its offset: restLocal[j] = translate(offset_j) * rotate(bindPose[j]),
// inverseBind[j] = inverse(restWorld[j]). Shapes assume the bind pose stands upright facing +Z with
// left = +X (our world convention). A skeleton whose offsets are bone-local (the Bandai Namco data:
// all-zero rotations collapse it into a line) needs its standing pose here, e.g.
// test::bandaiLikeCharacter().standingPose; a skeleton with world-aligned offsets (CMU) stands with
// identity rotations. Units: the skeleton's (cm for our data), Y up.
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "engine/character/SkinnedMesh.h"
#include "engine/motion/Skeleton.h"

namespace momask::character {

// momask::Error if bindPose is neither empty nor one rotation per joint, or the skeleton is empty.
SkinnedMesh buildCharacter(const motion::Skeleton& skeleton, const std::vector<glm::quat>& bindPose = {});

}  // namespace momask::character
