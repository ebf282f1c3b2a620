#include "engine/timeline/CharacterBake.h"

#include "engine/motion/ForwardKinematics.h"
#include "engine/util/Error.h"

namespace momask::timeline {

motion::Motion bakeCharacterMotion(const character::SkinnedMesh& mesh, const character::CharacterRig& rig, const motion::Motion& m) {
    const int J = mesh.jointCount();
    if (static_cast<int>(rig.sourceOf().size()) != J)
        throw Error("character bake: the rig drives " + std::to_string(rig.sourceOf().size()) + " joints, the character has " +
                    std::to_string(J));
    std::vector<motion::Joint> joints(J);
    for (int j = 0; j < J; ++j) {
        if (j > 0 && mesh.jointParents[j] < 0)
            throw Error("character bake: the character has several root joints ('" + mesh.jointNames[0] + "' and '" +
                        mesh.jointNames[j] + "'); only one-root characters can be exported with an animation");
        joints[j].name = mesh.jointNames[j];
        joints[j].parent = mesh.jointParents[j];
        joints[j].offset = glm::vec3(mesh.restLocal[j][3]);
    }
    motion::Motion out(motion::Skeleton(std::move(joints)), m.frameCount(), m.fps());
    std::vector<glm::quat> world(J);
    for (int t = 0; t < m.frameCount(); ++t) {
        const std::vector<glm::mat4> w = rig.jointWorld(motion::forwardKinematics(m, t));
        for (int j = 0; j < J; ++j) {
            glm::mat3 r(w[j]);
            for (int c = 0; c < 3; ++c) r[c] = glm::normalize(r[c]);
            world[j] = glm::normalize(glm::quat_cast(r));
            const int p = mesh.jointParents[j];
            out.localRotation(t, j) = p < 0 ? world[j] : glm::normalize(glm::inverse(world[p]) * world[j]);
        }
        out.rootPosition(t) = glm::vec3(w[0][3]) / rig.scale();
    }
    return out;
}

}  // namespace momask::timeline
