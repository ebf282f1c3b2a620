#include "ScriptedMotion.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "engine/motion/ForwardKinematics.h"

namespace momask::test {
namespace {

constexpr float kPi = glm::pi<float>();
constexpr float kGaitCycleSeconds = 1.0f, kStanceFraction = 0.6f;

glm::quat about(const glm::vec3& axis, float degrees) { return glm::angleAxis(degrees * kPi / 180.0f, axis); }

float smoothstep(float x) {
    x = std::clamp(x, 0.0f, 1.0f);
    return x * x * (3.0f - 2.0f * x);
}

// 0 outside [start, end], 1 inside after ramping over `ramp` seconds at both ends.
float window(float t, float start, float end, float ramp) {
    return smoothstep((t - start) / ramp) * smoothstep((end - t) / ramp);
}

// Foot position ahead of the hip (cm) at gait phase [0, 1): stance glides back by `stride`, swing returns.
float footAhead(float phase, float stride) {
    if (phase < kStanceFraction) return stride * (0.5f - phase / kStanceFraction);
    return stride * (smoothstep((phase - kStanceFraction) / (1.0f - kStanceFraction)) - 0.5f);
}

}  // namespace

motion::Motion scriptedMotion(const SyntheticCharacter& character, const MotionScript& script) {
    const int frames = static_cast<int>(std::lround(script.seconds * script.fps));
    const int J = character.skeleton.jointCount();
    const CharacterLimbs& limbs = character.limbs;
    const float thigh = glm::length(character.skeleton.joint(limbs.lowerLeg[0]).offset);
    const float leg = thigh + glm::length(character.skeleton.joint(limbs.foot[0]).offset);
    const glm::vec3 up(0, 1, 0), leftAxis(1, 0, 0), forwardAxis(0, 0, 1);

    motion::Motion standing(character.skeleton, 1, script.fps);
    for (int j = 0; j < J; ++j) standing.localRotation(0, j) = character.standingPose[j];
    const std::vector<glm::quat> standingGlobal = motion::forwardKinematics(standing, 0).orientations;

    motion::Motion m(character.skeleton, frames, script.fps);
    const float dt = 1.0f / script.fps;
    float heading = script.initialHeadingDegrees;
    glm::vec3 ground(0.0f);
    float gaitPhase = 0.3f;   // left foot mid-stance, right foot mid-swing: both under the hips
    for (int t = 0; t < frames; ++t) {
        const float s = t * dt;
        std::vector<glm::quat> swing(J, glm::quat(1, 0, 0, 0));   // world-axis swings in the body frame
        auto add = [&](int joint, const glm::quat& q) { swing[joint] = q * swing[joint]; };

        float stride = 0.0f;
        for (const auto& w : script.walks) {
            if (s < w.start || s >= w.end) continue;
            const float a = (heading + w.directionDegrees) * kPi / 180.0f;
            ground += w.speed * dt * glm::vec3(std::sin(a), 0.0f, std::cos(a));
            if (w.steps) stride = w.speed * kStanceFraction * kGaitCycleSeconds;
        }
        if (stride > 0.0f) {
            for (int side = 0; side < 2; ++side) {
                const float phase = std::fmod(gaitPhase + 0.5f * side, 1.0f);
                add(limbs.upperLeg[side], about(leftAxis, -std::asin(footAhead(phase, stride) / leg) * 180.0f / kPi));
            }
            gaitPhase = std::fmod(gaitPhase + dt / kGaitCycleSeconds, 1.0f);
        }
        for (const auto& turn : script.turns)
            if (s >= turn.start && s < turn.end) heading += turn.degrees * dt / (turn.end - turn.start);

        float drop = 0.0f;
        for (const auto& c : script.crouches) {
            const float bend = 60.0f * window(s, c.start, c.end, 0.2f);
            for (int side = 0; side < 2; ++side) {
                add(limbs.upperLeg[side], about(leftAxis, -bend));
                add(limbs.lowerLeg[side], about(leftAxis, bend));
            }
            drop += thigh * (1.0f - std::cos(bend * kPi / 180.0f));
        }
        for (const auto& r : script.raises) {
            const float outward = r.side == 0 ? 1.0f : -1.0f, lift = window(s, r.start, r.end, 0.15f);
            add(limbs.upperArm[r.side], about(forwardAxis, outward * r.degrees * lift));
            if (r.waveHertz > 0.0f)
                add(r.wristWave ? limbs.hand[r.side] : limbs.lowerArm[r.side],
                    about(forwardAxis, outward * 30.0f * lift * std::sin(2.0f * kPi * r.waveHertz * (s - r.start))));
        }
        float lean = script.leanDegrees;
        for (const auto& bow : script.bows) lean += bow.degrees * window(s, bow.start, bow.end, 0.3f);
        add(limbs.spine, about(leftAxis, lean));
        add(limbs.hips, about(up, heading));

        for (int j = 0; j < J; ++j) {
            const glm::quat& g = standingGlobal[j];
            m.localRotation(t, j) = glm::normalize(character.standingPose[j] * glm::inverse(g) * swing[j] * g);
        }
        m.rootPosition(t) = ground + glm::vec3(0.0f, character.hipsHeight - drop, 0.0f);
    }
    return m;
}

}  // namespace momask::test
