#pragma once
// Motions with known, timed facts for the motion-facts and caption tests: a script of walks,
// turns, hand raises (optionally waving), crouches and a torso lean, played on a synthetic
// character (SyntheticMotion.h). Centimetres, seconds, degrees; Y up; the character starts facing
// +Z rotated by `initialHeadingDegrees` about +Y (left = +X at heading 0); + angles are to the left.
//
// What each item does, so tests can state the expected facts exactly:
//   Walk   the root moves at `speed` cm/s in `directionDegrees` relative to the current facing
//          (0 forward, 90 left, 180 back). With `steps`, the legs swing in a 1.0 s gait cycle (60 %
//          stance, each foot planted while the body moves over it): two steps per second.
//   Turn   the heading changes linearly by `degrees` over [start, end].
//   Raise  one arm (0 = left, 1 = right) is abducted sideways by `degrees` (90 = hand at shoulder
//          height, 150 = above the head, 180 = straight up), ramping over 0.15 s after `start`
//          and before `end`, so at 150 deg the wrist is above the shoulder for about
//          [start + 0.07, end - 0.07]; with `waveHertz` > 0 the forearm swings +-30 deg sideways
//          at that rate from `start` to `end` (the wrist moves about 19 cm), or with `wristWave`
//          only the hand swings +-30 deg at the wrist (the wrist itself stays still).
//   Crouch thighs forward 60 deg, shins vertical, hips lowered to keep the feet down: hip height
//          over leg length about 0.76, ramping over 0.2 s inside [start, end].
//   Bow    the spine (and everything above it) tilts forward by `degrees`, ramping over 0.3 s
//          inside [start, end].
//   leanDegrees  the spine tilts forward by this much for the whole motion.
#include <vector>

#include "SyntheticMotion.h"

namespace momask::test {

struct MotionScript {
    struct Walk { float start, end, speed = 120.0f, directionDegrees = 0.0f; bool steps = true; };
    struct Turn { float start, end, degrees; };
    struct Raise { int side; float start, end, waveHertz = 0.0f, degrees = 150.0f; bool wristWave = false; };
    struct Crouch { float start, end; };
    struct Bow { float start, end, degrees; };

    float seconds = 4.0f;
    float fps = 30.0f;
    float initialHeadingDegrees = 0.0f;
    float leanDegrees = 0.0f;
    std::vector<Walk> walks;
    std::vector<Turn> turns;
    std::vector<Raise> raises;
    std::vector<Crouch> crouches;
    std::vector<Bow> bows;
};

motion::Motion scriptedMotion(const SyntheticCharacter& character, const MotionScript& script);

}  // namespace momask::test
