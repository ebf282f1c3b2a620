#pragma once
// An upright, symmetric standing pose for any humanoid skeleton (the bind pose of the default
// character and the reference pose for driving other characters, CharacterRig.h).
//
// Starting from an example pose (local rotations, e.g. a frame of real mocap, so the joints keep
// the data's twist conventions), every bone with a body role is swung by the shortest arc onto
// its ideal world direction: spine, chest, neck and head up (+Y); shoulders out sideways; arms
// down and 25° out from the body (an A-pose, kind to linear-blend skinning); thighs and shins
// straight down; feet forward and 30° down. The hips and the chest are turned
// as a whole so their left-right axis is +X (facing +Z). Joints without a role (and the head,
// hands and toes, which end their chains) keep their example rotation relative to their parent.
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "engine/character/BodyRoles.h"
#include "engine/motion/Skeleton.h"

namespace momask::character {

// example: [J] local rotations, or empty for identity. Throws momask::Error when the roles lack
// the hips or the example has the wrong size.
std::vector<glm::quat> standingPose(const motion::Skeleton& skeleton, const BodyRoleMap& roles,
                                    const std::vector<glm::quat>& example = {});

// The roles of a skeleton (BodyRoles.h): from its joint names, else from its zero-rotation pose
// (which stands for world-aligned skeletons such as CMU's).
BodyRoleMap skeletonRoles(const motion::Skeleton& skeleton);

}  // namespace momask::character
