#pragma once
// Forward kinematics: local rotations + root track -> global joint orientations and positions.
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/motion/Motion.h"

namespace momask::motion {

struct GlobalPose {
    std::vector<glm::quat> orientations;   // [J] world orientation of each joint
    std::vector<glm::vec3> positions;      // [J] world position of each joint (skeleton units)
};

// One frame. P_root = rootPosition, G_root = R_root; P_j = P_parent + G_parent * offset_j, G_j = G_parent * R_j.
GlobalPose forwardKinematics(const Motion& motion, int frame);
// All frames: positions [T][J] in skeleton units.
std::vector<std::vector<glm::vec3>> jointPositions(const Motion& motion);

}  // namespace momask::motion
