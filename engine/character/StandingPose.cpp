#include "engine/character/StandingPose.h"

#include <cmath>

#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Rotation.h"
#include "engine/util/Error.h"

namespace momask::character {
namespace {

using R = BodyRole;
constexpr int idx(BodyRole r) { return static_cast<int>(r); }

struct Target {
    R role;
    R child;          // the bone runs from role to child
    glm::vec3 dir;    // ideal world direction
};

}  // namespace

BodyRoleMap skeletonRoles(const motion::Skeleton& skeleton) {
    std::vector<std::string> names;
    std::vector<int> parents;
    for (const motion::Joint& j : skeleton.joints()) names.push_back(j.name), parents.push_back(j.parent);
    const std::vector<glm::vec3> rest = motion::forwardKinematics(motion::Motion(skeleton, 1, 30.0f), 0).positions;
    return guessBodyRoles(names, parents, rest).roles;
}

std::vector<glm::quat> standingPose(const motion::Skeleton& skeleton, const BodyRoleMap& roles, const std::vector<glm::quat>& example) {
    const int joints = skeleton.jointCount();
    if (!example.empty() && static_cast<int>(example.size()) != joints)
        throw Error("standing pose: the example has " + std::to_string(example.size()) + " rotations for " + std::to_string(joints) + " joints");
    if (roles[idx(R::Hips)] < 0) throw Error("standing pose: no joint of the skeleton is recognised as the hips");
    std::vector<glm::quat> local = example.empty() ? std::vector<glm::quat>(joints, glm::quat(1, 0, 0, 0)) : example;

    const float out = glm::radians(25.0f), footDown = glm::radians(30.0f);
    const glm::vec3 up(0, 1, 0), down(0, -1, 0);
    const glm::vec3 armL(std::sin(out), -std::cos(out), 0), armR(-std::sin(out), -std::cos(out), 0);
    const glm::vec3 foot(0, -std::sin(footDown), std::cos(footDown));
    const std::vector<Target> targets = {
        {R::Spine, R::Chest, up}, {R::Neck, R::Head, up},
        {R::ShoulderL, R::UpperArmL, {1, 0, 0}}, {R::UpperArmL, R::LowerArmL, armL}, {R::LowerArmL, R::HandL, armL},
        {R::ShoulderR, R::UpperArmR, {-1, 0, 0}}, {R::UpperArmR, R::LowerArmR, armR}, {R::LowerArmR, R::HandR, armR},
        {R::UpperLegL, R::LowerLegL, down}, {R::LowerLegL, R::FootL, down}, {R::FootL, R::ToesL, foot},
        {R::UpperLegR, R::LowerLegR, down}, {R::LowerLegR, R::FootR, down}, {R::FootR, R::ToesR, foot}};

    // Positions of joints in the current pose (root at the origin), recomputed after each change:
    // the skeleton is small, so clarity wins over incremental updates.
    auto posed = [&] {
        motion::Motion m(skeleton, 1, 30.0f);
        for (int j = 0; j < joints; ++j) m.localRotation(0, j) = local[j];
        m.rootPosition(0) = glm::vec3(0.0f);
        return motion::forwardKinematics(m, 0);
    };
    // Applies a world-space turn to joint j, keeping its children's world rotations relative to it.
    auto turn = [&](int j, const glm::quat& world) {
        const motion::GlobalPose g = posed();
        const glm::quat parent = skeleton.parent(j) >= 0 ? g.orientations[skeleton.parent(j)] : glm::quat(1, 0, 0, 0);
        local[j] = glm::normalize(glm::inverse(parent) * world * g.orientations[j]);
    };
    auto at = [&](const motion::GlobalPose& g, R r) { return g.positions[roles[idx(r)]]; };
    auto has = [&](std::initializer_list<R> rs) {
        for (R r : rs)
            if (roles[idx(r)] < 0) return false;
        return true;
    };

    // The first non-degenerate direction from role `from` to one of `to` (zero-length bones, as in
    // CMU's LHipJoint or LeftCollar, are skipped); zero when there is none.
    auto direction = [&](const motion::GlobalPose& g, R from, std::initializer_list<R> to) {
        for (R r : to)
            if (roles[idx(r)] >= 0 && roles[idx(from)] >= 0) {
                const glm::vec3 d = at(g, r) - at(g, from);
                if (glm::length(d) > 1e-4f) return glm::normalize(d);
            }
        return glm::vec3(0.0f);
    };
    // Left-right axis from the first pair of partner roles that are apart.
    auto across = [&](const motion::GlobalPose& g, std::initializer_list<std::pair<R, R>> pairs) {
        for (const auto& [left, right] : pairs)
            if (roles[idx(left)] >= 0 && roles[idx(right)] >= 0) {
                const glm::vec3 d = at(g, left) - at(g, right);
                if (glm::length(d) > 1e-4f) return glm::normalize(d);
            }
        return glm::vec3(0.0f);
    };
    // Turns `joint` so that its up and left-right axes become +Y and +X.
    auto upright = [&](R joint, const glm::vec3& upDir, const glm::vec3& leftDir) {
        if (glm::length(upDir) == 0.0f || glm::length(leftDir) == 0.0f || std::abs(glm::dot(upDir, leftDir)) > 0.99f) return;
        turn(roles[idx(joint)], motion::quatBetweenFrames(upDir + 0.5f * leftDir, upDir - 0.5f * leftDir, up + glm::vec3(0.5f, 0, 0),
                                                          up - glm::vec3(0.5f, 0, 0)));
    };
    {   // hips: spine up, legs' left-right axis +X
        const motion::GlobalPose g = posed();
        upright(R::Hips, direction(g, R::Hips, {R::Spine, R::Chest, R::Neck, R::Head}),
                across(g, {{R::UpperLegL, R::UpperLegR}, {R::LowerLegL, R::LowerLegR}}));
    }
    if (has({R::Chest})) {   // chest: neck up, shoulders' axis +X
        const motion::GlobalPose g = posed();
        upright(R::Chest, direction(g, R::Chest, {R::Neck, R::Head}),
                across(g, {{R::ShoulderL, R::ShoulderR}, {R::UpperArmL, R::UpperArmR}, {R::LowerArmL, R::LowerArmR}}));
    }
    for (const Target& t : targets) {   // parents before children: the list runs down each chain
        if (!has({t.role, t.child})) continue;
        const motion::GlobalPose g = posed();
        const glm::vec3 bone = at(g, t.child) - at(g, t.role);
        if (glm::length(bone) < 1e-6f) continue;
        turn(roles[idx(t.role)], motion::quatBetween(glm::normalize(bone), glm::normalize(t.dir)));
    }
    return local;
}

}  // namespace momask::character
