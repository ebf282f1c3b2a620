#include "SyntheticMotion.h"

#include <cmath>
#include <string>

#include <glm/gtc/constants.hpp>

#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Rotation.h"

namespace momask::test {
namespace {

using motion::Joint;
using motion::Skeleton;

constexpr float kPi = glm::pi<float>();

Joint joint(const std::string& name, int parent, glm::vec3 offset, const std::string& order) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.rotationOrder = order;
    return j;
}

Joint endJoint(const std::string& name, int parent, glm::vec3 offset, const std::string& order, glm::vec3 endSite) {
    Joint j = joint(name, parent, offset, order);
    j.endSite = endSite;
    return j;
}

// A world orientation given by where local X and Y go (Z = X × Y).
glm::quat frame(glm::vec3 x, glm::vec3 y) {
    x = glm::normalize(x);
    y = glm::normalize(y);
    return glm::normalize(glm::quat_cast(glm::mat3(x, y, glm::cross(x, y))));
}

// The right-side partner of a left limb frame, by the Bandai Namco convention: the reflection across
// the YZ plane as a proper rotation (M G M, M = diag(-1, 1, 1)), turned 180 degrees about the bone (local X).
glm::quat rightLimbFrame(const glm::quat& g) { return glm::quat(g.w, g.x, -g.y, -g.z) * glm::quat(0, 1, 0, 0); }

std::vector<glm::quat> localFromGlobal(const Skeleton& skeleton, const std::vector<glm::quat>& global) {
    std::vector<glm::quat> local(global.size());
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const int p = skeleton.parent(j);
        local[j] = glm::normalize(p < 0 ? global[j] : glm::inverse(global[p]) * global[j]);
    }
    return local;
}

float radians(float degrees) { return degrees * kPi / 180.0f; }
glm::quat aboutX(float degrees) { return glm::angleAxis(radians(degrees), glm::vec3(1, 0, 0)); }
glm::quat aboutY(float degrees) { return glm::angleAxis(radians(degrees), glm::vec3(0, 1, 0)); }
glm::quat aboutZ(float degrees) { return glm::angleAxis(radians(degrees), glm::vec3(0, 0, 1)); }

// Builds a motion from per-frame world-axis swings applied on top of the standing pose:
// with every ancestor standing, joint j's world orientation becomes swing_j * G_standing_j.
class SwingMotionBuilder {
public:
    SwingMotionBuilder(const SyntheticCharacter& character, int frames, float fps)
        : character_(character), motion_(character.skeleton, frames, fps) {
        motion::Motion standing(character.skeleton, 1, fps);
        for (int j = 0; j < standing.jointCount(); ++j) standing.localRotation(0, j) = character.standingPose[j];
        standingGlobal_ = motion::forwardKinematics(standing, 0).orientations;
        for (int t = 0; t < frames; ++t)
            for (int j = 0; j < motion_.jointCount(); ++j) motion_.localRotation(t, j) = character.standingPose[j];
    }

    void swing(int frame, int joint, const glm::quat& worldSwing) {
        if (joint < 0) return;
        const glm::quat& g = standingGlobal_[joint];
        motion_.localRotation(frame, joint) =
            glm::normalize(character_.standingPose[joint] * glm::inverse(g) * worldSwing * g);
    }
    void setRoot(int frame, const glm::vec3& position) { motion_.rootPosition(frame) = position; }
    motion::Motion take() { return std::move(motion_); }

private:
    const SyntheticCharacter& character_;
    motion::Motion motion_;
    std::vector<glm::quat> standingGlobal_;
};

// Deterministic uniform numbers in [0, 1) (splitmix32-style), identical on every platform.
class UnitRandom {
public:
    explicit UnitRandom(std::uint32_t seed) : state_(seed * 2654435761u + 1u) {}
    float next() {
        std::uint32_t z = (state_ += 0x9E3779B9u);
        z = (z ^ (z >> 16)) * 0x85EBCA6Bu;
        z = (z ^ (z >> 13)) * 0xC2B2AE35u;
        z ^= z >> 16;
        return static_cast<float>(z >> 8) / static_cast<float>(1u << 24);
    }

private:
    std::uint32_t state_;
};

}  // namespace

SyntheticCharacter bandaiLikeCharacter() {
    const std::string o = "ZXY";
    const glm::vec3 zero(0.0f);
    // Offsets as in the data: bone along local +X (left, centre) / -X (right, x negated);
    // the hip and shoulder offsets of the right side mirror the left in their parent's frame.
    std::vector<Joint> j = {
        joint("Hips", -1, {0.0f, 90.0f, 0.0f}, o),                        // 0
        joint("Spine", 0, {15.7f, 0.0f, 0.0f}, o),                        // 1
        joint("Chest", 1, {9.0f, -0.4f, 0.0f}, o),                        // 2
        joint("Neck", 2, {16.4f, 0.0f, 0.0f}, o),                         // 3
        endJoint("Head", 3, {6.5f, 0.0f, 0.0f}, o, {10.0f, 0.0f, 0.0f}),  // 4
        joint("Shoulder_L", 2, {13.0f, -0.24f, 5.0f}, o),                 // 5
        joint("UpperArm_L", 5, {5.3f, 0.0f, 0.0f}, o),                    // 6
        joint("LowerArm_L", 6, {24.3f, 0.0f, 0.0f}, o),                   // 7
        endJoint("Hand_L", 7, {22.3f, 0.0f, 0.0f}, o, zero),              // 8
        joint("Shoulder_R", 2, {13.0f, -0.24f, -5.0f}, o),                // 9
        joint("UpperArm_R", 9, {-5.3f, 0.0f, 0.0f}, o),                   // 10
        joint("LowerArm_R", 10, {-24.3f, 0.0f, 0.0f}, o),                 // 11
        endJoint("Hand_R", 11, {-22.3f, 0.0f, 0.0f}, o, zero),            // 12
        joint("UpperLeg_L", 0, {-2.2f, -6.5f, 0.0f}, o),                  // 13
        joint("LowerLeg_L", 13, {39.1f, 0.0f, 0.0f}, o),                  // 14
        joint("Foot_L", 14, {41.0f, 0.0f, 0.0f}, o),                      // 15
        endJoint("Toes_L", 15, {11.8f, 0.0f, 0.0f}, o, zero),             // 16
        joint("UpperLeg_R", 0, {-2.2f, 6.5f, 0.0f}, o),                   // 17
        joint("LowerLeg_R", 17, {-39.1f, 0.0f, 0.0f}, o),                 // 18
        joint("Foot_R", 18, {-41.0f, 0.0f, 0.0f}, o),                     // 19
        endJoint("Toes_R", 19, {-11.8f, 0.0f, 0.0f}, o, zero),            // 20
    };
    SyntheticCharacter c;
    c.skeleton = Skeleton(std::move(j));
    c.hipsHeight = 90.0f;

    // Standing world orientations (where local X, Y go), left and centre; the right side mirrors the left.
    const glm::vec3 up(0, 1, 0), down(0, -1, 0), left(1, 0, 0), forward(0, 0, 1);
    const glm::quat hips = frame(up, -left), spine = frame(up, forward);
    const glm::quat arm = frame(down, left), leg = frame(down, forward);
    const glm::quat foot = frame({0.0f, -0.4f, 0.917f}, {0.0f, 0.917f, 0.4f}), toes = frame(forward, up);
    const glm::quat shoulder(1, 0, 0, 0);
    std::vector<glm::quat> global = {hips, spine, spine, spine, spine, shoulder, arm, arm, arm};
    for (int k = 5; k <= 8; ++k) global.push_back(rightLimbFrame(global[k]));
    for (const glm::quat& g : {leg, leg, foot, toes}) global.push_back(g);
    for (int k = 13; k <= 16; ++k) global.push_back(rightLimbFrame(global[k]));
    c.standingPose = localFromGlobal(c.skeleton, global);

    c.limbs.hips = 0;
    c.limbs.spine = 1;
    c.limbs.head = 4;
    c.limbs.upperArm = {6, 10};
    c.limbs.lowerArm = {7, 11};
    c.limbs.hand = {8, 12};
    c.limbs.upperLeg = {13, 17};
    c.limbs.lowerLeg = {14, 18};
    c.limbs.foot = {15, 19};
    return c;
}

SyntheticCharacter cmuLikeCharacter() {
    const std::string body = "ZYX", arm = "ZXY";
    std::vector<Joint> j = {joint("Hips", -1, {0.0f, 95.0f, 0.0f}, body)};   // 0
    auto add = [&](Joint joint) {
        j.push_back(std::move(joint));
        return static_cast<int>(j.size()) - 1;
    };
    SyntheticCharacter c;
    for (int side = 0; side < 2; ++side) {
        const float s = side == 0 ? 1.0f : -1.0f;   // left is +X
        const std::string L = side == 0 ? "L" : "R", Side = side == 0 ? "Left" : "Right";
        const int hipJoint = add(joint(L + "HipJoint", 0, {s * 2.0f, -1.0f, 0.0f}, body));
        const int hip = add(joint(Side + "Hip", hipJoint, {s * 7.0f, -4.0f, 1.0f}, body));
        const int knee = add(joint(Side + "Knee", hip, {0.0f, -42.0f, 0.0f}, body));
        const int ankle = add(joint(Side + "Ankle", knee, {0.0f, -41.0f, 0.0f}, body));
        add(endJoint(Side + "Toe", ankle, {0.0f, -4.0f, 13.0f}, body, {0.0f, 0.0f, 4.0f}));
        c.limbs.upperLeg[side] = hip;
        c.limbs.lowerLeg[side] = knee;
        c.limbs.foot[side] = ankle;
    }
    const int lowerback = add(joint("lowerback", 0, {0.0f, 5.0f, 0.0f}, body));
    const int chest = add(joint("Chest", lowerback, {0.0f, 12.0f, 0.0f}, body));
    const int neck = add(joint("Neck", chest, {0.0f, 20.0f, 0.0f}, body));
    c.limbs.head = add(endJoint("Head", neck, {0.0f, 8.0f, 0.0f}, body, {0.0f, 10.0f, 0.0f}));
    for (int side = 0; side < 2; ++side) {
        const float s = side == 0 ? 1.0f : -1.0f;
        const std::string l = side == 0 ? "l" : "r", Side = side == 0 ? "Left" : "Right";
        const int collar = add(joint(Side + "Collar", chest, {s * 3.0f, 17.0f, 0.0f}, arm));
        const int shoulder = add(joint(Side + "Shoulder", collar, {s * 13.0f, 0.0f, 0.0f}, arm));
        const int elbow = add(joint(Side + "Elbow", shoulder, {0.0f, -28.0f, 0.0f}, arm));
        const int wrist = add(joint(Side + "Wrist", elbow, {0.0f, -24.0f, 0.0f}, arm));
        c.limbs.hand[side] = add(endJoint(l + "hand", wrist, {0.0f, -8.0f, 0.0f}, arm, {0.0f, -6.0f, 0.0f}));
        c.limbs.upperArm[side] = shoulder;
        c.limbs.lowerArm[side] = elbow;
    }
    c.skeleton = Skeleton(std::move(j));
    c.standingPose.assign(c.skeleton.jointCount(), glm::quat(1, 0, 0, 0));
    c.hipsHeight = 95.0f;
    c.limbs.hips = 0;
    c.limbs.spine = lowerback;
    return c;
}

motion::Motion walkingMotion(const SyntheticCharacter& character, int frames, float fps) {
    SwingMotionBuilder b(character, frames, fps);
    const CharacterLimbs& l = character.limbs;
    for (int t = 0; t < frames; ++t) {
        const float seconds = t / fps, phase = 2.0f * kPi * seconds;   // one stride cycle per second
        for (int side = 0; side < 2; ++side) {
            const float p = phase + side * kPi;
            b.swing(t, l.upperLeg[side], aboutX(-25.0f * std::sin(p)));
            b.swing(t, l.lowerLeg[side], aboutX(30.0f * (0.5f - 0.5f * std::cos(p + 0.5f))));
            b.swing(t, l.foot[side], aboutX(10.0f * std::sin(p)));
            b.swing(t, l.upperArm[side], aboutX(20.0f * std::sin(p)) * aboutZ((side == 0 ? 1.0f : -1.0f) * 8.0f));
            b.swing(t, l.lowerArm[side], aboutX(-15.0f * (1.0f + 0.3f * std::sin(p))));
        }
        b.swing(t, l.hips, aboutY(5.0f * std::sin(phase)));
        b.swing(t, l.spine, aboutY(-4.0f * std::sin(phase)));
        b.swing(t, l.head, aboutX(3.0f * std::sin(2.0f * phase)));
        b.setRoot(t, {1.5f * std::sin(phase), character.hipsHeight - 1.0f + std::cos(2.0f * phase), 120.0f * seconds});
    }
    return b.take();
}

motion::Motion wavingMotion(const SyntheticCharacter& character, int frames, float fps) {
    SwingMotionBuilder b(character, frames, fps);
    const CharacterLimbs& l = character.limbs;
    for (int t = 0; t < frames; ++t) {
        const float seconds = t / fps, wave = std::sin(2.0f * kPi * 1.5f * seconds);
        b.swing(t, l.upperArm[1], aboutZ(-100.0f) * aboutX(-10.0f));
        b.swing(t, l.lowerArm[1], aboutZ(-40.0f + 30.0f * wave));
        b.swing(t, l.hand[1], aboutZ(10.0f * wave));
        b.swing(t, l.upperArm[0], aboutZ(6.0f));
        b.swing(t, l.head, aboutZ(5.0f * std::sin(2.0f * kPi * 0.5f * seconds)));
        b.swing(t, l.hips, aboutY(10.0f));
        b.setRoot(t, {0.5f * wave, character.hipsHeight, 0.0f});
    }
    return b.take();
}

motion::Motion sinusoidMotion(const motion::Skeleton& skeleton, int frames, float fps, std::uint32_t seed,
                              float amplitudeDegrees) {
    motion::Motion m(skeleton, frames, fps);
    UnitRandom random(seed);
    struct Wave { float amplitude, hertz, phase; };
    std::vector<Wave> waves(static_cast<size_t>(skeleton.jointCount()) * 3 + 3);
    for (Wave& w : waves) w = {amplitudeDegrees * (0.2f + 0.8f * random.next()), 0.2f + 1.3f * random.next(), 2.0f * kPi * random.next()};
    auto value = [&](size_t k, float seconds) { return waves[k].amplitude * std::sin(2.0f * kPi * waves[k].hertz * seconds + waves[k].phase); };
    const glm::vec3 base = skeleton.jointCount() > 0 ? skeleton.joint(0).offset : glm::vec3(0.0f);
    for (int t = 0; t < frames; ++t) {
        const float s = t / fps;
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const size_t k = static_cast<size_t>(j) * 3;
            m.localRotation(t, j) = motion::quatFromEulerDegrees("XYZ", {value(k, s), value(k + 1, s), value(k + 2, s)});
        }
        const size_t r = waves.size() - 3;
        m.rootPosition(t) = base + glm::vec3(0.5f * value(r, s), 0.1f * value(r + 1, s), 0.7f * value(r + 2, s));
    }
    return m;
}

}  // namespace momask::test
