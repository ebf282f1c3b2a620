// Rendering a timeline: root alignment, Cut and Blend seams measured against the clips themselves,
// feet planted during blends, resampling, the frame map, and the Inbetween window.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/TimelineFixtures.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Rotation.h"
#include "engine/timeline/FootPlanter.h"
#include "engine/timeline/InbetweenWindow.h"
#include "engine/timeline/RootAlignment.h"
#include "engine/timeline/SeamReport.h"
#include "engine/timeline/TwoBoneIk.h"

namespace momask::timeline {
namespace {

constexpr float kDegrees = 180.0f / 3.14159265f;

float angleDifference(float a, float b) {
    float d = std::fmod(a - b + 3.0f * 3.14159265f, 2.0f * 3.14159265f) - 3.14159265f;
    return std::fabs(d);
}

// A motion turned by `yaw` about +Y and moved to `offset` (XZ), as a clip generated elsewhere would be.
motion::Motion turned(motion::Motion m, float yaw, glm::vec2 offset) {
    Placement p;
    p.yaw = yaw;
    p.targetXZ = offset;
    return place(m, p);
}

TEST(TimelineRender, EmptyAndSingleClip) {
    EXPECT_EQ(Timeline().render().motion.frameCount(), 0);
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    Timeline t;
    t.add(test::clipOf(test::walkingMotion(c, 40, 30.0f), "walk"));
    t.trim(0, 5, 35);
    const RenderedTrack r = t.render();
    ASSERT_EQ(r.motion.frameCount(), 30);
    EXPECT_TRUE(r.seams.empty());
    EXPECT_EQ(r.frames[0].clip, 0);
    EXPECT_FLOAT_EQ(r.frames[0].sourceFrame, 5.0f);
    EXPECT_FLOAT_EQ(r.frames[29].sourceFrame, 34.0f);
    EXPECT_EQ(r.motion.rootPosition(0), t.clip(0).motion->rootPosition(5)) << "the first clip stays where it is";
}

TEST(TimelineRender, CutAlignsTheNextClipWhereAndFacingWhereThePreviousEnded) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    Timeline t;
    t.add(test::clipOf(test::walkingMotion(c, 60, 30.0f), "walk"));
    Transition cut;
    cut.kind = TransitionKind::Cut;
    // The second walk was made facing +X, far away; aligned it must continue along +Z from the first's end.
    t.add(test::clipOf(turned(test::walkingMotion(c, 60, 30.0f), 1.5708f, {500.0f, -300.0f}), "turned walk"), cut);
    const RenderedTrack r = t.render();
    ASSERT_EQ(r.motion.frameCount(), 120);
    ASSERT_EQ(r.clipStart.size(), 2u);
    const int first = r.clipStart[1];
    EXPECT_EQ(first, 60);
    EXPECT_EQ(r.seams[0].windowFirst, 60);
    const glm::vec3 end = r.motion.rootPosition(first - 1), start = r.motion.rootPosition(first);
    const float gap = glm::length(glm::vec2(start.x - end.x, start.z - end.z));
    const motion::Motion a = r.motion.slice(0, first), b = r.motion.slice(first, 60);
    const float facingError = angleDifference(facingAt(a, first - 1), facingAt(b, 0)) * kDegrees;
    const glm::vec3 travel = b.rootPosition(59) - b.rootPosition(0);
    const float direction = std::atan2(travel.x, travel.z) * kDegrees;
    std::printf("[alignment] root XZ gap at the cut %.4f cm, height kept %.3f -> %.3f cm, facing difference %.3f deg, "
                "second clip travels at %.2f deg from +Z (%.1f cm)\n",
                gap, end.y, start.y, facingError, direction, glm::length(travel));
    EXPECT_LT(gap, 1e-3f);
    EXPECT_NEAR(start.y, t.clip(1).motion->rootPosition(0).y, 1e-4f);
    EXPECT_LT(facingError, 0.01f);
    EXPECT_LT(std::fabs(direction), 3.0f) << "the facing includes the pelvis' sway, so the path may differ by a little";
    EXPECT_EQ(r.frames[first].clip, 1);
    EXPECT_FLOAT_EQ(r.frames[first].sourceFrame, 0.0f);
}

SeamReport reportFor(TransitionKind kind, const char* label, RenderedTrack* track = nullptr) {
    const Timeline t = test::walkWaveWalk(kind);
    RenderedTrack r = t.render();
    const SeamReport s = SeamReport::measure(r);
    std::printf("[%s] %d frames\n%s\n", label, r.motion.frameCount(), s.summary().c_str());
    if (track) *track = std::move(r);
    return s;
}

TEST(TimelineRender, BlendSeamsAreNoFasterThanTheClipsAndTheRootPathIsContinuous) {
    RenderedTrack r;
    const SeamReport s = reportFor(TransitionKind::Blend, "walk-wave-walk, blend 0.5 s", &r);
    EXPECT_EQ(r.motion.frameCount(), 270 - 2 * 15);
    ASSERT_EQ(s.seams.size(), 2u);
    EXPECT_LE(s.jointSpeedRatio(), 1.5f);
    EXPECT_LE(s.maxSeamRootStep, 1.5f * s.maxInsideRootStep);
    EXPECT_GT(s.maxInsideJointSpeed, 1.0f);
    // The frame map: a window frame names both clips and a weight.
    const Seam& seam = r.seams[0];
    EXPECT_EQ(seam.windowFrames, 15);
    const FrameSource& mid = r.frames[seam.windowFirst + 7];
    EXPECT_EQ(mid.clip, 1);
    EXPECT_EQ(mid.previousClip, 0);
    EXPECT_NEAR(mid.weight, 0.5f, 1e-5f);
    EXPECT_FLOAT_EQ(mid.previousSourceFrame, 90.0f - 15.0f + 7.0f);
}

TEST(TimelineRender, CutSeamsKeepTheRootContinuousButThePoseJumps) {
    const SeamReport cut = reportFor(TransitionKind::Cut, "walk-wave-walk, cut");
    const SeamReport blend = reportFor(TransitionKind::Blend, "walk-wave-walk, blend (for comparison)");
    EXPECT_LE(cut.maxSeamRootStep, 1.5f * cut.maxInsideRootStep) << "the root path is continuous";
    EXPECT_GT(cut.maxSeamJointSpeed, 2.0f * blend.maxSeamJointSpeed) << "a cut between different poses is a visible jump";
}

TEST(TimelineRender, CutBetweenConsecutivePartsOfOneWalkIsSeamless) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const auto walk = test::shared(test::walkingMotion(c, 180, 30.0f));
    Timeline t;
    t.add(Clip::fromMotion(walk, "walk part 1"));
    Transition cut;
    cut.kind = TransitionKind::Cut;
    t.add(Clip::fromMotion(walk, "walk part 2"), cut);
    t.add(Clip::fromMotion(walk, "walk part 3"), cut);
    t.trim(0, 0, 60);
    t.trim(1, 60, 120);
    t.trim(2, 120, 180);
    const SeamReport s = SeamReport::measure(t.render());
    std::printf("[one walk cut in three]\n%s\n", s.summary().c_str());
    EXPECT_LE(s.jointSpeedRatio(), 1.5f);
    EXPECT_LE(s.rootStepRatio(), 1.5f);
}

// Largest per-frame horizontal ankle movement while a foot is in contact in both clips of a window.
struct Slide {
    float maxStep = 0.0f;          // cm/frame
    float maxStepInReach = 0.0f;   // cm/frame, where the leg is not fully stretched
    int frames = 0;                // foot-frames measured
    int outOfReach = 0;            // of which the leg is stretched to its limit
};

Slide windowSlide(const Timeline& t, const RenderedTrack& r) {
    const FootPlanter planter(t.skeleton());
    std::vector<FootFlags> contacts;
    for (const Clip& c : t.clips()) contacts.push_back(planter.contacts(*c.motion));
    const std::vector<std::vector<glm::vec3>> p = motion::jointPositions(r.motion);
    Slide s;
    for (const Seam& seam : r.seams)
        for (int side = 0; side < 2; ++side)
            for (int o = seam.windowFirst + 1; o < seam.windowFirst + seam.windowFrames; ++o) {
                const FrameSource& f = r.frames[o];
                const FrameSource& g = r.frames[o - 1];
                auto both = [&](const FrameSource& x) {
                    return contacts[x.clip][side][static_cast<int>(x.sourceFrame)] &&
                           contacts[x.previousClip][side][static_cast<int>(x.previousSourceFrame)];
                };
                if (!both(f) || !both(g)) continue;
                const int ankle = planter.ankle(side), knee = t.skeleton().parent(ankle), hip = t.skeleton().parent(knee);
                const glm::vec3 d = p[o][ankle] - p[o - 1][ankle];
                const float step = glm::length(glm::vec2(d.x, d.z));
                s.maxStep = std::max(s.maxStep, step);
                ++s.frames;
                // Two-bone IK stops short of a target beyond the leg's length (0.999 of it): counted apart.
                const float reach = glm::distance(p[o][hip], p[o][ankle]);
                const float length = glm::distance(p[o][hip], p[o][knee]) + glm::distance(p[o][knee], p[o][ankle]);
                if (reach > 0.9985f * length) ++s.outOfReach;
                else s.maxStepInReach = std::max(s.maxStepInReach, step);
            }
    return s;
}

TEST(TimelineRender, PlantedFeetDoNotSlideDuringABlend) {
    const Timeline t = test::walkWaveWalk(TransitionKind::Blend);
    RenderOptions off;
    off.plantFeet = false;
    const RenderedTrack planted = t.render(), plain = t.render(off);
    const Slide withIk = windowSlide(t, planted), without = windowSlide(t, plain);
    int solved = 0;
    for (const Seam& s : planted.seams) solved += s.plantedFootFrames;
    std::printf("[feet] %d foot-frames in contact in both clips inside the windows; largest ankle slide per frame: %.4f cm "
                "planted (%.4f cm where the leg can reach; %d foot-frames stretched to full length; IK on %d foot-frames) "
                "vs %.4f cm with a plain crossfade\n",
                withIk.frames, withIk.maxStep, withIk.maxStepInReach, withIk.outOfReach, solved, without.maxStep);
    ASSERT_GT(withIk.frames, 0) << "the fixture must have planted feet in a window";
    EXPECT_LT(withIk.maxStepInReach, 0.05f);
    EXPECT_LT(withIk.maxStep, 0.1f * without.maxStep) << "even a stretched leg slides far less";
    EXPECT_GT(without.maxStep, 0.5f) << "the plain crossfade slides, so the check is live";
    // Planting does not break the seams.
    const SeamReport s = SeamReport::measure(planted);
    EXPECT_LE(s.jointSpeedRatio(), 1.5f);
}

TEST(TimelineRender, TwoBoneIkReachesTargetsInReachAndStopsShortOtherwise) {
    std::uint32_t seed = 7;
    auto next = [&] { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / 16777216.0f - 0.5f; };
    float worst = 0.0f;
    for (int i = 0; i < 200; ++i) {
        LegPose leg;
        leg.hip = {10.0f * next(), 90.0f, 5.0f * next()};
        leg.hipRotation = glm::normalize(glm::quat(1.0f, next(), next(), next()));
        leg.knee = leg.hip + leg.hipRotation * glm::vec3(0, -42, 0);
        leg.kneeRotation = glm::normalize(leg.hipRotation * glm::angleAxis(0.6f * (next() + 0.5f), glm::vec3(1, 0, 0)));
        leg.ankle = leg.knee + leg.kneeRotation * glm::vec3(0, -40, 0);
        const glm::vec3 target = leg.hip + glm::normalize(glm::vec3(next(), -1.0f, next())) * (20.0f + 60.0f * (next() + 0.5f));
        const LegPose out = solveTwoBoneIk(leg, target, {0, 0, 1});
        worst = std::max(worst, glm::distance(out.ankle, target));
        // The result is a rigid leg: bone lengths kept and the ankle where the rotations put it.
        EXPECT_NEAR(glm::distance(out.knee, out.hip), 42.0f, 1e-3f);
        EXPECT_NEAR(glm::distance(out.ankle, out.knee), 40.0f, 1e-3f);
        EXPECT_LT(glm::distance(out.knee + out.kneeRotation * glm::vec3(0, -40, 0), out.ankle), 1e-3f);
        EXPECT_LT(glm::distance(out.hip + out.hipRotation * glm::vec3(0, -42, 0), out.knee), 1e-3f);
    }
    EXPECT_LT(worst, 1e-3f) << "targets 20..80 cm from the hip are all in reach of a 42 + 40 cm leg";
    LegPose straight;
    straight.hip = {0, 90, 0};
    straight.knee = {0, 48, 0};
    straight.ankle = {0, 8, 0};
    const LegPose bent = solveTwoBoneIk(straight, {0, 30, 0}, {0, 0, 1});
    EXPECT_LT(glm::distance(bent.ankle, glm::vec3(0, 30, 0)), 1e-3f);
    EXPECT_GT(bent.knee.z, 1.0f) << "a straight leg bends with the knee forward";
    const LegPose far = solveTwoBoneIk(straight, {0, -100, 0}, {0, 0, 1});
    EXPECT_NEAR(glm::distance(far.ankle, straight.hip), 82.0f * 0.999f, 0.05f) << "out of reach: straight, short of the target";
}

TEST(TimelineRender, ClipsAtAnotherFpsAreResampled) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    Timeline t(30.0f);
    t.add(test::clipOf(test::walkingMotion(c, 60, 30.0f), "walk 30"));
    t.add(test::clipOf(test::walkingMotion(c, 120, 60.0f), "walk 60"));
    const RenderedTrack r = t.render();
    EXPECT_EQ(r.motion.frameCount(), 60 + 60 - 15);
    EXPECT_FLOAT_EQ(r.frames.back().sourceFrame, 118.0f);
    EXPECT_EQ(r.motion.fps(), 30.0f);
}

TEST(TimelineRender, InbetweenUsesTheGeneratedWindowOrFallsBackToBlend) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    Timeline t = test::walkWaveWalk(TransitionKind::Inbetween);
    const RenderedTrack fallback = t.render();
    ASSERT_EQ(fallback.seams.size(), 2u);
    EXPECT_TRUE(fallback.seams[0].inbetweenMissing);
    EXPECT_FALSE(fallback.notes.empty());
    const RenderedTrack blend = test::walkWaveWalk(TransitionKind::Blend).render();
    EXPECT_EQ(fallback.motion.rootPosition(100), blend.motion.rootPosition(100)) << "absent: rendered like Blend";

    // A generated window: the fallback's own window frames, shifted up 5 cm so that we can see them.
    const Seam& seam = fallback.seams[0];
    motion::Motion window = *captureInbetween(fallback.motion, seam.windowFirst, seam.windowFrames);
    for (int k = 0; k < window.frameCount(); ++k) window.rootPosition(k).y += 5.0f;
    Transition in = t.transition(0);
    in.generated = test::shared(window);
    t.setTransition(0, in);
    const RenderedTrack r = t.render();
    EXPECT_FALSE(r.seams[0].inbetweenMissing);
    EXPECT_TRUE(r.frames[seam.windowFirst].generated);
    EXPECT_LT(glm::distance(r.motion.rootPosition(seam.windowFirst + 3), fallback.motion.rootPosition(seam.windowFirst + 3) + glm::vec3(0, 5, 0)),
              1e-3f);
    EXPECT_EQ(r.motion.frameCount(), fallback.motion.frameCount());

    // A window of the wrong length is not used.
    in.generated = test::shared(fallback.motion.slice(seam.windowFirst, seam.windowFrames - 1));
    t.setTransition(0, in);
    EXPECT_TRUE(t.render().seams[0].inbetweenMissing);
}

// A generated window is stored relative to the frame before it: when an earlier clip changes where
// the later clips land, the window moves with them instead of jumping back to the old place.
TEST(TimelineRender, AGeneratedWindowFollowsWhenEarlierClipsMoveTheTrack) {
    Timeline t = test::walkWaveWalk(TransitionKind::Inbetween);
    const RenderedTrack before = t.render();
    const Seam seam = before.seams[1];
    Transition in = t.transition(1);
    in.generated = captureInbetween(before.motion, seam.windowFirst, seam.windowFrames);
    t.setTransition(1, in);
    t.trim(0, 0, t.clip(0).trimmedFrames() - 20);   // clips 1 and 2 now land elsewhere
    ASSERT_TRUE(t.transition(1).generated) << "not a neighbour of clip 0: the window is kept";
    const RenderedTrack after = t.render();
    const Seam& moved = after.seams[1];
    ASSERT_FALSE(moved.inbetweenMissing);
    // The window's first frame continues from the frame before it as it did before the edit.
    const GroundFrame was = GroundFrame::of(before.motion.rootPosition(seam.windowFirst - 1), before.motion.localRotation(seam.windowFirst - 1, 0));
    const GroundFrame now = GroundFrame::of(after.motion.rootPosition(moved.windowFirst - 1), after.motion.localRotation(moved.windowFirst - 1, 0));
    for (int k : {0, seam.windowFrames - 1}) {
        const glm::vec3 a = was.toLocal(before.motion.rootPosition(seam.windowFirst + k));
        const glm::vec3 b = now.toLocal(after.motion.rootPosition(moved.windowFirst + k));
        EXPECT_LT(glm::distance(a, b), 1e-2f) << "window frame " << k;
    }
}

TEST(TimelineRender, ShortClipsClampTheWindow) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    Timeline t;
    t.add(test::clipOf(test::walkingMotion(c, 60, 30.0f), "long"));
    t.add(test::clipOf(test::wavingMotion(c, 6, 30.0f), "short"));
    const RenderedTrack r = t.render();
    EXPECT_TRUE(r.seams[0].windowClamped);
    EXPECT_EQ(r.seams[0].windowFrames, 5);
    EXPECT_EQ(r.motion.frameCount(), 61);
}

}  // namespace
}  // namespace momask::timeline
