#include "ui/RestPose.h"

#include <glm/gtc/quaternion.hpp>

namespace momask::ui {

motion::Motion restPose(const character::SkinnedMesh& mesh) {
    std::vector<motion::Joint> joints;
    for (int j = 0; j < mesh.jointCount(); ++j) {
        motion::Joint joint;
        joint.name = mesh.jointNames[j];
        joint.parent = mesh.jointParents[j];
        joint.offset = glm::vec3(mesh.restLocal[j][3]);
        joints.push_back(std::move(joint));
    }
    motion::Motion pose(motion::Skeleton(std::move(joints)), 1, 30.0f);
    for (int j = 0; j < mesh.jointCount(); ++j) pose.localRotation(0, j) = glm::quat_cast(glm::mat3(mesh.restLocal[j]));
    pose.rootPosition(0) = glm::vec3(mesh.restLocal[0][3]);
    return pose;
}

}  // namespace momask::ui
