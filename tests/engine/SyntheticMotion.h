#pragma once
// Synthetic skeletons and motions built in code, for tests that must not depend on real mocap.
//
// Two characters, both in centimetres, Y up, facing +Z, left = +X, standing on y = 0:
//   bandaiLikeCharacter(): the Bandai Namco skeleton after folding joint_Root into Hips — 21 joints,
//     root Hips, the data's joint names, order and approximate bone lengths. Like the data, its rest
//     offsets are bone-local (each bone along local +X on the left and centre, -X on the right, so
//     all rotations zero collapse it into a line) and every joint uses rotation order ZXY; only
//     `standingPose` makes it stand. Left/right partners follow the data's mirror convention.
//   cmuLikeCharacter(): a CMU-style skeleton — 25 joints, world-aligned offsets (all rotations zero
//     = standing with arms down), names like LeftHip / RightHip / lhand / rhand / LHipJoint,
//     rotation order ZYX on the body and ZXY on the arms.
//
// Motions (local rotations = standingPose composed with world-axis swings, so they look the same on
// either character):
//   walkingMotion: walks along +Z at 120 cm/s with a 1.0 s stride cycle; legs and arms swing as
//     sinusoids half a cycle apart, knees bend, hips bob 2 cm, pelvis and head turn slightly.
//   wavingMotion: stands, right arm raised sideways, forearm waving ±30° at 1.5 Hz, head tilting.
//   sinusoidMotion: every joint of any skeleton rotates about all three local axes with distinct
//     frequencies and phases (amplitude up to `amplitudeDegrees`), root drifts on a Lissajous
//     curve; deterministic for a given seed. For round trips and resampling on arbitrary skeletons.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "engine/motion/Motion.h"

namespace momask::test {

// Indices of the limbs a synthetic motion animates; [0] = left, [1] = right.
struct CharacterLimbs {
    int hips = -1, spine = -1, head = -1;
    std::array<int, 2> upperLeg{-1, -1}, lowerLeg{-1, -1}, foot{-1, -1};
    std::array<int, 2> upperArm{-1, -1}, lowerArm{-1, -1}, hand{-1, -1};
};

struct SyntheticCharacter {
    motion::Skeleton skeleton;
    std::vector<glm::quat> standingPose;   // [J] local rotations of the upright standing pose
    float hipsHeight = 0.0f;               // cm, root height in the standing pose
    CharacterLimbs limbs;
};

SyntheticCharacter bandaiLikeCharacter();
SyntheticCharacter cmuLikeCharacter();

motion::Motion walkingMotion(const SyntheticCharacter& character, int frames, float fps);
motion::Motion wavingMotion(const SyntheticCharacter& character, int frames, float fps);
motion::Motion sinusoidMotion(const motion::Skeleton& skeleton, int frames, float fps, std::uint32_t seed = 1,
                              float amplitudeDegrees = 60.0f);

}  // namespace momask::test
