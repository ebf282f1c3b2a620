// Motion facts on scripted motions whose answers are known by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>

#include "ScriptedMotion.h"
#include "SteppingMotion.h"
#include "SyntheticMotion.h"
#include "TestData.h"
#include "engine/data/MotionFacts.h"
#include "engine/motion/Bvh.h"
#include "engine/util/Error.h"

using namespace momask;
using data::Direction;
using test::MotionScript;

namespace {

data::MotionFacts factsOf(const MotionScript& script) {
    return data::analyseMotion(test::scriptedMotion(test::bandaiLikeCharacter(), script));
}

MotionScript walkThreeMetresThenTurnLeft() {
    MotionScript s;
    s.seconds = 4.5f;
    s.walks = {{0.0f, 4.5f}};
    s.turns = {{2.5f, 3.5f, 90.0f}};
    return s;
}

MotionScript raiseRightHandAndWaveThreeTimes() {
    MotionScript s;
    s.seconds = 3.5f;
    s.raises = {{1, 1.0f, 2.5f, 2.0f}};
    return s;
}

}  // namespace

TEST(MotionFacts, StandingStillHasNoMovementTurnOrRaise) {
    MotionScript s;
    s.seconds = 3.0f;
    const auto f = factsOf(s);
    EXPECT_FLOAT_EQ(f.durationSeconds, 3.0f);
    EXPECT_NEAR(f.bodyScale, 80.1f / 80.0f, 1e-4f);
    EXPECT_FALSE(f.locomotes);
    EXPECT_EQ(f.displacementDirection, Direction::None);
    EXPECT_LT(f.pathLengthCm, 1.0f);
    EXPECT_FALSE(f.movingAtStart);
    EXPECT_FALSE(f.movingAtEnd);
    EXPECT_EQ(f.turn, Direction::None);
    EXPECT_NEAR(f.headingChangeDegrees, 0.0f, 0.5f);
    EXPECT_NEAR(f.initialHeadingDegrees, 0.0f, 0.5f);
    for (const auto* hand : {&f.leftHand, &f.rightHand}) {
        EXPECT_FALSE(hand->raised);
        EXPECT_FALSE(hand->aboveShoulder);
        EXPECT_FALSE(hand->aboveHead);
        EXPECT_FALSE(hand->waves);
        EXPECT_LT(hand->peakAboveShoulderCm, -30.0f);   // arms hang down
    }
    EXPECT_NEAR(f.meanForwardLeanDegrees, 0.0f, 1.0f);
    EXPECT_NEAR(f.meanHipHeightRatio, 1.0f, 0.01f);   // straight legs
    EXPECT_FALSE(f.crouches);
    EXPECT_EQ(f.stepCount, 0);
    EXPECT_EQ(f.cadenceStepsPerMinute, 0.0f);
}

TEST(MotionFacts, WalkThreeMetresForwardThenTurnNinetyDegreesLeft) {
    const auto f = factsOf(walkThreeMetresThenTurnLeft());
    EXPECT_TRUE(f.locomotes);
    EXPECT_TRUE(f.movingAtStart);
    EXPECT_TRUE(f.movingAtEnd);
    EXPECT_NEAR(f.pathLengthCm, 120.0f * 134 / 30, 10.0f);
    EXPECT_NEAR(f.meanSpeedCmPerSecond, 120.0f * 134 / 135, 3.0f);
    EXPECT_NEAR(f.peakSpeedMetersPerSecond(), 1.2f, 0.05f);
    // 3 m ahead, a quarter circle of radius 76 cm to the left, then 1.2 m along +X.
    EXPECT_NEAR(f.netDisplacementCm, std::hypot(376.4f, 196.4f), 10.0f);
    EXPECT_NEAR(f.displacementAngleDegrees, 27.6f, 2.0f);
    EXPECT_EQ(f.displacementDirection, Direction::ForwardLeft);
    EXPECT_NEAR(f.headingChangeDegrees, 90.0f, 3.0f);
    EXPECT_EQ(f.turn, Direction::Left);
    EXPECT_NEAR(f.turning.start, 2.6f, 0.2f);
    EXPECT_NEAR(f.turning.end, 3.4f, 0.2f);
    EXPECT_TRUE(f.turnsWhileMoving);
    EXPECT_NEAR(f.cadenceStepsPerMinute, 120.0f, 10.0f);
    EXPECT_NEAR(f.stepCount, 9, 1);
    EXPECT_FALSE(f.leftHand.raised);
    EXPECT_FALSE(f.rightHand.raised);
    EXPECT_FALSE(f.crouches);
    EXPECT_GT(f.meanHipHeightRatio, 0.9f);
}

TEST(MotionFacts, TurnRightInPlace) {
    MotionScript s;
    s.seconds = 3.5f;
    s.turns = {{1.0f, 2.5f, -120.0f}};
    const auto f = factsOf(s);
    EXPECT_FALSE(f.locomotes);
    EXPECT_EQ(f.turn, Direction::Right);
    EXPECT_NEAR(f.headingChangeDegrees, -120.0f, 3.0f);
    EXPECT_NEAR(f.turning.start, 1.15f, 0.2f);
    EXPECT_NEAR(f.turning.end, 2.35f, 0.2f);
    EXPECT_FALSE(f.turnsWhileMoving);
}

TEST(MotionFacts, TurnAcrossTheBackwardHeadingUnwraps) {
    MotionScript s;
    s.seconds = 3.0f;
    s.initialHeadingDegrees = 150.0f;   // turning left passes heading 180 = -180
    s.turns = {{0.5f, 2.5f, 100.0f}};
    const auto f = factsOf(s);
    EXPECT_NEAR(f.initialHeadingDegrees, 150.0f, 1.0f);
    EXPECT_NEAR(f.headingChangeDegrees, 100.0f, 3.0f);
    EXPECT_EQ(f.turn, Direction::Left);
}

TEST(MotionFacts, SmallHeadingChangeIsNoTurn) {
    MotionScript s;
    s.seconds = 2.0f;
    s.turns = {{0.5f, 1.5f, 20.0f}};
    const auto f = factsOf(s);
    EXPECT_NEAR(f.headingChangeDegrees, 20.0f, 2.0f);
    EXPECT_EQ(f.turn, Direction::None);
    EXPECT_EQ(f.turning.seconds(), 0.0f);
}

TEST(MotionFacts, RaiseRightHandAndWaveThreeTimes) {
    const auto f = factsOf(raiseRightHandAndWaveThreeTimes());
    const auto& r = f.rightHand;
    EXPECT_TRUE(r.raised);
    EXPECT_EQ(r.raiseCount, 1);
    EXPECT_NEAR(r.raise.start, 1.07f, 0.1f);
    EXPECT_NEAR(r.raise.end, 2.43f, 0.1f);
    EXPECT_NEAR(r.raisedSeconds, 1.4f, 0.15f);
    EXPECT_GT(r.peakAboveShoulderCm, 30.0f);
    EXPECT_TRUE(r.waves);
    EXPECT_GE(r.waveReversals, 5);   // three back-and-forth cycles: six extremes
    EXPECT_LE(r.waveReversals, 6);
    // Measured at the fingertips, 22.3 + 18 cm from the elbow, swinging between 120 and 180 deg.
    EXPECT_NEAR(r.waveAmplitudeCm, 40.3f * std::sin(2.094f), 4.0f);
    EXPECT_GE(r.wave.start, 1.0f);
    EXPECT_LE(r.wave.end, 2.5f);
    EXPECT_FALSE(f.leftHand.raised);
    EXPECT_FALSE(f.leftHand.waves);
    EXPECT_FALSE(f.locomotes);
    EXPECT_EQ(f.turn, Direction::None);
}

TEST(MotionFacts, RaisingWithoutWavingIsNoWave) {
    MotionScript s;
    s.seconds = 3.0f;
    s.raises = {{0, 0.5f, 2.5f, 0.0f, 180.0f}};
    const auto f = factsOf(s);
    EXPECT_TRUE(f.leftHand.raised);
    EXPECT_TRUE(f.leftHand.aboveShoulder);
    EXPECT_TRUE(f.leftHand.aboveHead);
    EXPECT_FALSE(f.leftHand.waves);
    EXPECT_LT(f.leftHand.waveReversals, 2);   // the arm passing overhead and back: at most one
    EXPECT_FALSE(f.rightHand.raised);
}

TEST(MotionFacts, RaiseToShoulderHeightIsRaisedButNotAboveTheShoulder) {
    MotionScript s;
    s.seconds = 2.0f;
    s.raises = {{1, 0.5f, 1.5f, 0.0f, 90.0f}};
    const auto f = factsOf(s);
    EXPECT_TRUE(f.rightHand.raised);
    EXPECT_FALSE(f.rightHand.aboveShoulder);
    EXPECT_FALSE(f.rightHand.aboveHead);
    EXPECT_NEAR(f.rightHand.peakAboveShoulderCm, 0.0f, 1.0f);
}

TEST(MotionFacts, BriefArmSwingsAreNotRaises) {
    MotionScript s;
    s.seconds = 3.0f;
    s.raises = {{0, 0.5f, 0.9f, 0.0f, 120.0f}, {0, 1.5f, 1.9f, 0.0f, 120.0f}};   // 0.4 s each
    EXPECT_FALSE(factsOf(s).leftHand.raised);
}

TEST(MotionFacts, WavingTheHandAtTheWristCounts) {
    MotionScript s;
    s.seconds = 3.0f;
    s.raises = {{0, 0.5f, 2.5f, 1.5f, 150.0f, true}};
    const auto f = factsOf(s);
    EXPECT_TRUE(f.leftHand.raised);
    EXPECT_TRUE(f.leftHand.waves);
    EXPECT_GE(f.leftHand.waveReversals, 4);
    EXPECT_NEAR(f.leftHand.waveAmplitudeCm, 18.0f * std::sin(2.094f), 3.0f);   // 18 cm hand, 120..180 deg
    EXPECT_FALSE(f.rightHand.waves);
}

TEST(MotionFacts, TwoSeparateRaisesAreCounted) {
    MotionScript s;
    s.seconds = 4.0f;
    s.raises = {{1, 0.5f, 1.5f}, {1, 2.5f, 3.5f}};
    const auto f = factsOf(s);
    EXPECT_EQ(f.rightHand.raiseCount, 2);
    EXPECT_NEAR(f.rightHand.raisedSeconds, 1.75f, 0.2f);
}

TEST(MotionFacts, SidestepLeftStartsAndStopsStill) {
    MotionScript s;
    s.seconds = 3.0f;
    s.walks = {{0.5f, 2.5f, 100.0f, 90.0f, false}};
    const auto f = factsOf(s);
    EXPECT_TRUE(f.locomotes);
    EXPECT_EQ(f.displacementDirection, Direction::Left);
    EXPECT_NEAR(f.displacementAngleDegrees, 90.0f, 2.0f);
    EXPECT_NEAR(f.netDisplacementCm, 200.0f, 5.0f);
    EXPECT_EQ(f.turn, Direction::None);
    EXPECT_FALSE(f.movingAtStart);
    EXPECT_FALSE(f.movingAtEnd);
    EXPECT_NEAR(f.moving.start, 0.5f, 0.3f);
    EXPECT_NEAR(f.moving.end, 2.5f, 0.3f);
}

TEST(MotionFacts, WalkBackwardAndDirectionIsRelativeToTheInitialFacing) {
    MotionScript s;
    s.seconds = 2.0f;
    s.initialHeadingDegrees = 90.0f;   // facing +X
    s.walks = {{0.0f, 2.0f, 80.0f, 180.0f, false}};
    const auto f = factsOf(s);
    EXPECT_NEAR(f.initialHeadingDegrees, 90.0f, 1.0f);
    EXPECT_EQ(f.displacementDirection, Direction::Backward);
    EXPECT_NEAR(std::abs(f.displacementAngleDegrees), 180.0f, 2.0f);
}

TEST(MotionFacts, SpeedsFollowTheTrack) {
    MotionScript s;
    s.seconds = 3.0f;
    s.walks = {{0.5f, 2.5f, 150.0f}};
    const auto f = factsOf(s);
    EXPECT_NEAR(f.pathLengthCm, 300.0f, 6.0f);
    EXPECT_NEAR(f.meanSpeedCmPerSecond, 100.0f, 3.0f);
    EXPECT_NEAR(f.peakSpeedCmPerSecond, 150.0f, 5.0f);
    EXPECT_NEAR(f.movingSeconds, 2.0f, 0.3f);
    EXPECT_EQ(f.displacementDirection, Direction::Forward);
}

TEST(MotionFacts, CrouchLowersTheHips) {
    MotionScript s;
    s.seconds = 3.5f;
    s.crouches = {{1.0f, 2.5f}};
    const auto f = factsOf(s);
    EXPECT_TRUE(f.crouches);
    EXPECT_NEAR(f.minHipHeightRatio, (39.1f * 0.5f + 41.0f) / 80.1f, 0.02f);
    EXPECT_NEAR(f.crouch.start, 1.15f, 0.15f);
    EXPECT_NEAR(f.crouch.end, 2.35f, 0.15f);
    EXPECT_FALSE(f.locomotes);
}

TEST(MotionFacts, TorsoLeanIsSignedForward) {
    MotionScript s;
    s.seconds = 1.0f;
    s.leanDegrees = 25.0f;
    // The spine tilts at its base: hips->spine (15.7 cm) stays upright, spine->neck (25.4 cm) tilts 25 deg.
    const float expected = std::atan2(25.4f * std::sin(0.436f), 15.7f + 25.4f * std::cos(0.436f)) * 57.2958f;
    EXPECT_NEAR(factsOf(s).meanForwardLeanDegrees, expected, 1.0f);
    EXPECT_NEAR(factsOf(s).peakForwardLeanDegrees, expected, 1.0f);
    s.leanDegrees = -15.0f;
    EXPECT_LT(factsOf(s).meanForwardLeanDegrees, -5.0f);
}

TEST(MotionFacts, BowIsAPeakOfTheLean) {
    MotionScript s;
    s.seconds = 3.0f;
    s.bows = {{1.0f, 2.0f, 60.0f}};
    const auto f = factsOf(s);
    EXPECT_GT(f.peakForwardLeanDegrees, 35.0f);
    EXPECT_NEAR(f.peakLeanSeconds, 1.5f, 0.25f);
    EXPECT_LT(f.meanForwardLeanDegrees, 0.5f * f.peakForwardLeanDegrees);
}

TEST(MotionFacts, StartDirectionIsTheFirstSecondOfMoving) {
    MotionScript s = walkThreeMetresThenTurnLeft();
    EXPECT_EQ(factsOf(s).startDirection, Direction::Forward);
    s.walks = {{0.5f, 2.5f, 100.0f, 90.0f, false}};   // sidestep left, no turn
    s.turns.clear();
    EXPECT_EQ(factsOf(s).startDirection, Direction::Left);
    MotionScript still;
    EXPECT_EQ(factsOf(still).startDirection, Direction::None);
}

TEST(MotionFacts, CmuNamesAndSyntheticFixturesWork) {
    const auto cmu = test::cmuLikeCharacter();
    const auto walk = data::analyseMotion(test::walkingMotion(cmu, 90, 30.0f));
    EXPECT_TRUE(walk.locomotes);
    EXPECT_EQ(walk.displacementDirection, Direction::Forward);
    EXPECT_NEAR(walk.meanSpeedCmPerSecond, 120.0f * 89 / 90, 10.0f);
    EXPECT_NEAR(walk.bodyScale, 83.0f / 80.0f, 1e-3f);
    for (const auto& c : {cmu, test::bandaiLikeCharacter()}) {
        const auto wave = data::analyseMotion(test::wavingMotion(c, 90, 30.0f));
        EXPECT_TRUE(wave.rightHand.raised);
        EXPECT_TRUE(wave.rightHand.waves);
        EXPECT_FALSE(wave.leftHand.raised);
        EXPECT_FALSE(wave.locomotes);
    }
}

TEST(MotionFacts, ThresholdsScaleWithTheSkeleton) {
    motion::Motion m = test::scriptedMotion(test::bandaiLikeCharacter(), walkThreeMetresThenTurnLeft());
    for (int j = 0; j < m.jointCount(); ++j) m.skeleton().setOffset(j, m.skeleton().joint(j).offset * 0.01f);
    for (int t = 0; t < m.frameCount(); ++t) m.rootPosition(t) *= 0.01f;
    const auto f = data::analyseMotion(m);
    EXPECT_NEAR(f.bodyScale, 0.801f / 80.0f, 1e-5f);
    EXPECT_TRUE(f.locomotes);
    EXPECT_NEAR(f.pathLengthCm, 1.2f * 134 / 30, 0.1f);   // skeleton units (metres here)
    EXPECT_EQ(f.turn, Direction::Left);
    EXPECT_NEAR(f.cadenceStepsPerMinute, 120.0f, 10.0f);
}

TEST(MotionFacts, DirectionSectors) {
    EXPECT_EQ(data::directionFromAngle(0.0f), Direction::Forward);
    EXPECT_EQ(data::directionFromAngle(20.0f), Direction::Forward);
    EXPECT_EQ(data::directionFromAngle(44.0f), Direction::ForwardLeft);
    EXPECT_EQ(data::directionFromAngle(100.0f), Direction::Left);
    EXPECT_EQ(data::directionFromAngle(-60.0f), Direction::ForwardRight);
    EXPECT_EQ(data::directionFromAngle(-70.0f), Direction::Right);
    EXPECT_EQ(data::directionFromAngle(180.0f), Direction::Backward);
    EXPECT_EQ(data::directionFromAngle(-170.0f), Direction::Backward);
    EXPECT_EQ(data::directionFromAngle(530.0f), Direction::Backward);
    EXPECT_EQ(data::directionName(Direction::BackwardLeft), "backward-left");
    EXPECT_EQ(data::directionName(Direction::None), "none");
}

TEST(MotionFacts, RejectsTooShortMotionsAndMissingJoints) {
    const auto c = test::bandaiLikeCharacter();
    EXPECT_THROW(data::analyseMotion(motion::Motion(c.skeleton, 1, 30.0f)), Error);
    motion::Joint hips, head;
    hips.name = "Hips";
    head.name = "Head";
    head.parent = 0;
    const motion::Motion headless(motion::Skeleton({hips, head}), 10, 30.0f);
    try {
        data::analyseMotion(headless);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("left shoulder"), std::string::npos) << e.what();
    }
}

TEST(MotionFacts, APlantedWalkSteps) {
    test::Gait walk;   // 1.1 m/s, two steps a second, feet planted in stance
    const auto f = data::analyseMotion(test::steppingMotion(test::bandaiLikeCharacter(), walk));
    EXPECT_TRUE(f.locomotes);
    EXPECT_NEAR(f.contactStepCount, 10, 1);
    EXPECT_EQ(f.alternatingContactSteps, f.contactStepCount);
    EXPECT_NEAR(f.contactCadenceStepsPerMinute, 120.0f, 5.0f);
    EXPECT_LT(f.footSkateCmPerSecond, 2.0f);
    EXPECT_NEAR(f.contactFraction[0], 0.6f, 0.1f);
    EXPECT_NEAR(f.contactFraction[1], 0.6f, 0.1f);
    EXPECT_EQ(f.flightFraction, 0.0f);
    EXPECT_NEAR(f.footSkateLimitCmPerSecond, 0.3f * f.meanSpeedCmPerSecond, 0.5f);
    EXPECT_TRUE(f.stepping);
    EXPECT_FALSE(f.running);

    walk.backward = true;   // backing up steps too
    walk.speed = 80.0f;
    const auto back = data::analyseMotion(test::steppingMotion(test::bandaiLikeCharacter(), walk));
    EXPECT_TRUE(back.stepping);
    EXPECT_EQ(back.displacementDirection, Direction::Backward);
    EXPECT_EQ(back.turn, Direction::None);
}

TEST(MotionFacts, AGlideWithoutStepsIsNotStepping) {
    MotionScript s;   // the root travels 1.2 m/s, the legs stand still: the feet slide along the floor
    s.seconds = 5.0f;
    s.walks = {{0.0f, 5.0f, 120.0f, 0.0f, false}};
    const auto f = factsOf(s);
    EXPECT_TRUE(f.locomotes) << "the root's travel alone still locomotes";
    EXPECT_EQ(f.contactStepCount, 0);
    EXPECT_EQ(f.contactCadenceStepsPerMinute, 0.0f);
    EXPECT_NEAR(f.footSkateCmPerSecond, 120.0f, 2.0f);
    EXPECT_EQ(f.contactFraction[0], 1.0f);
    EXPECT_FALSE(f.stepping);
    EXPECT_FALSE(f.running);

    s.walks = {{0.0f, 5.0f, 26.0f, 0.0f, false}};   // a slow drift (0.26 m/s)
    const auto drift = factsOf(s);
    EXPECT_TRUE(drift.locomotes);
    EXPECT_NEAR(drift.footSkateCmPerSecond, 26.0f, 1.0f);
    EXPECT_FALSE(drift.stepping);
}

TEST(MotionFacts, SkatingStepsAreNotStepping) {
    test::Gait walk;
    walk.slip = 0.5f;   // each stance foot slides forward at half the body's speed
    const auto skating = data::analyseMotion(test::steppingMotion(test::bandaiLikeCharacter(), walk));
    EXPECT_NEAR(skating.contactStepCount, 10, 1) << "the feet still lift and land";
    EXPECT_NEAR(skating.footSkateCmPerSecond, 55.0f, 2.0f);
    EXPECT_GT(skating.footSkateCmPerSecond, skating.footSkateLimitCmPerSecond);
    EXPECT_FALSE(skating.stepping);

    walk.slip = 0.15f;   // a little slide (16 cm/s) is within the limit (33 cm/s at 1.1 m/s)
    const auto slight = data::analyseMotion(test::steppingMotion(test::bandaiLikeCharacter(), walk));
    EXPECT_NEAR(slight.footSkateCmPerSecond, 16.5f, 2.0f);
    EXPECT_TRUE(slight.stepping);
}

TEST(MotionFacts, ARunHasFlightAndAFastWalkHasNone) {
    test::Gait run;
    run.speed = 280.0f;
    run.cycleSeconds = 0.7f;   // 171 steps a minute
    run.stanceFraction = 0.35f;
    run.liftCm = 20.0f;
    const auto r = data::analyseMotion(test::steppingMotion(test::bandaiLikeCharacter(), run));
    EXPECT_TRUE(r.stepping);
    EXPECT_NEAR(r.contactCadenceStepsPerMinute, 171.0f, 6.0f);
    EXPECT_GT(r.flightFraction, 0.1f);
    EXPECT_LT(r.footSkateCmPerSecond, 5.0f);
    EXPECT_TRUE(r.running);

    test::Gait brisk;   // 2 m/s and 150 steps a minute, but always a foot on the floor
    brisk.speed = 200.0f;
    brisk.cycleSeconds = 0.8f;
    const auto w = data::analyseMotion(test::steppingMotion(test::bandaiLikeCharacter(), brisk));
    EXPECT_TRUE(w.stepping);
    EXPECT_EQ(w.flightFraction, 0.0f);
    EXPECT_FALSE(w.running);

    run.speed = 150.0f;   // a slow jog is no run either
    EXPECT_FALSE(data::analyseMotion(test::steppingMotion(test::bandaiLikeCharacter(), run)).running);
}

TEST(MotionFacts, StampingInPlaceIsNoStep) {
    test::Gait stamp;
    stamp.speed = 0.0f;   // the feet lift and land where they were
    const auto f = data::analyseMotion(test::steppingMotion(test::bandaiLikeCharacter(), stamp));
    EXPECT_FALSE(f.locomotes);
    EXPECT_EQ(f.contactStepCount, 0);
    EXPECT_FALSE(f.stepping);
}

TEST(MotionFacts, TheSteppingFactsWorkOnTheCmuSkeleton) {
    const auto f = data::analyseMotion(test::steppingMotion(test::cmuLikeCharacter(), test::Gait{}));
    EXPECT_TRUE(f.stepping);
    EXPECT_NEAR(f.contactCadenceStepsPerMinute, 120.0f, 5.0f);
}

// Real walks and runs of both Bandai sets step; the runs at 1.8 m/s or more run, the walks do not.
TEST(MotionFacts, RealWalksAndRunsStep) {
    MOMASK_REQUIRE_MOCAP(mocap);
    std::map<std::string, std::vector<std::filesystem::path>> byContent;
    for (const char* set : {"dataset-1", "dataset-2"})
        for (const auto& entry : std::filesystem::directory_iterator(mocap / "bandai-namco" / set / "data")) {
            if (entry.path().extension() != ".bvh") continue;
            const std::string stem = entry.path().stem().string();
            const size_t a = stem.find('_'), b = stem.find('_', a + 1);
            const std::string content = stem.substr(a + 1, b - a - 1);
            if (content == "walk" || content == "run" || content == "dash" || content == "walk-back" || content == "walk-turn-left")
                byContent[content].push_back(entry.path());
        }
    for (auto& [content, files] : byContent) {
        std::sort(files.begin(), files.end());
        const int n = std::min<int>(16, static_cast<int>(files.size()));
        int longEnough = 0, stepping = 0, fast = 0, running = 0;
        std::string misses;
        for (int i = 0; i < n; ++i) {
            const std::filesystem::path& file = files[i * files.size() / n];
            const data::MotionFacts f = data::analyseMotion(motion::readBvh(file));
            if (f.durationSeconds < 2.0f) continue;   // a few takes are cut to a second
            ++longEnough;
            stepping += f.stepping;
            if (!f.stepping) misses += " " + file.stem().string();
            const bool isRun = content == "run" || content == "dash";
            if (isRun && f.meanSpeedCmPerSecond >= 180.0f) {
                ++fast;
                running += f.running;
            }
            if (!isRun) {
                EXPECT_FALSE(f.running) << file.stem().string() << " walks at " << f.meanSpeedCmPerSecond << " cm/s";
            }
        }
        EXPECT_GE(stepping, longEnough - 1) << content << " not stepping:" << misses;
        EXPECT_GE(running, fast - fast / 8) << content;
    }
}

TEST(MotionFacts, RealClipsMeasureWhatTheirLabelsSay) {
    MOMASK_REQUIRE_MOCAP(mocap);
    // Six takes per content of dataset-2, spread over the sorted file list (all styles).
    std::map<std::string, std::vector<std::filesystem::path>> byContent;
    for (const auto& entry : std::filesystem::directory_iterator(mocap / "bandai-namco" / "dataset-2" / "data")) {
        const std::string stem = entry.path().stem().string();
        if (entry.path().extension() != ".bvh") continue;
        const size_t a = stem.find('_'), b = stem.find('_', a + 1);
        byContent[stem.substr(a + 1, b - a - 1)].push_back(entry.path());
    }
    using Check = std::function<bool(const data::MotionFacts&)>;
    const auto only = [](bool left, bool right) {
        return [=](const data::MotionFacts& f) {
            const auto waves = [](const data::HandFacts& h) { return h.raised && h.waves; };
            return waves(f.leftHand) == left && waves(f.rightHand) == right && f.leftHand.raised == left &&
                   f.rightHand.raised == right && !f.locomotes;
        };
    };
    const auto raisesOnly = [](bool left, bool right) {
        return [=](const data::MotionFacts& f) {
            return f.leftHand.raised == left && f.rightHand.raised == right && !f.leftHand.waves && !f.rightHand.waves;
        };
    };
    const std::map<std::string, Check> expected = {
        {"walk", [](const data::MotionFacts& f) { return f.locomotes && f.startDirection == Direction::Forward && f.turn == Direction::None; }},
        {"run", [](const data::MotionFacts& f) { return f.locomotes && f.meanSpeedCmPerSecond >= 150.0f && f.cadenceStepsPerMinute > 120.0f; }},
        {"walk-turn-left", [](const data::MotionFacts& f) { return f.turn == Direction::Left && f.turnsWhileMoving; }},
        {"walk-turn-right", [](const data::MotionFacts& f) { return f.turn == Direction::Right && f.turnsWhileMoving; }},
        {"wave-left-hand", only(true, false)},
        {"wave-right-hand", only(false, true)},
        {"wave-both-hands", only(true, true)},
        {"raise-up-left-hand", raisesOnly(true, false)},
        {"raise-up-right-hand", raisesOnly(false, true)},
        {"raise-up-both-hands", raisesOnly(true, true)},
    };
    ASSERT_EQ(byContent.size(), expected.size());
    for (auto& [content, files] : byContent) {
        std::sort(files.begin(), files.end());
        int agree = 0;
        std::string misses;
        for (int i = 0; i < 6; ++i) {
            const std::filesystem::path& file = files[i * files.size() / 6];
            if (expected.at(content)(data::analyseMotion(motion::readBvh(file)))) ++agree;
            else misses += " " + file.stem().string();
        }
        EXPECT_GE(agree, 5) << content << ":" << misses;
    }
}
