// Editing a timeline: add/insert/remove/move/trim/duplicate/transitions/replace, each with the error
// that names the clip, and the strong guarantee (a failed edit changes nothing).
#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/TimelineFixtures.h"
#include "engine/util/Error.h"

namespace momask::timeline {
namespace {

using test::clipOf;

std::vector<std::string> ids(const Timeline& t) {
    std::vector<std::string> v;
    for (const Clip& c : t.clips()) v.push_back(c.id);
    return v;
}

TEST(TimelineEdit, AddInsertRemoveKeepOneTransitionPerPair) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    Timeline t;
    EXPECT_EQ(t.add(clipOf(test::walkingMotion(c, 30, 30.0f), "a")), "clip-1");
    EXPECT_TRUE(t.transitions().empty());
    t.add(clipOf(test::wavingMotion(c, 30, 30.0f), "b"));
    Transition cut;
    cut.kind = TransitionKind::Cut;
    t.insert(1, clipOf(test::walkingMotion(c, 20, 30.0f), "mid"), cut);
    EXPECT_EQ(ids(t), (std::vector<std::string>{"clip-1", "clip-3", "clip-2"}));
    ASSERT_EQ(t.transitions().size(), 2u);
    EXPECT_EQ(t.transition(0).kind, TransitionKind::Cut);
    EXPECT_EQ(t.transition(1).kind, TransitionKind::Blend);
    EXPECT_EQ(t.clip(1).trimFirst, 0);
    EXPECT_EQ(t.clip(1).trimLast, 20) << "a new clip plays its whole motion";
    t.remove(1);
    EXPECT_EQ(ids(t), (std::vector<std::string>{"clip-1", "clip-2"}));
    ASSERT_EQ(t.transitions().size(), 1u);
    EXPECT_EQ(t.transition(0).kind, TransitionKind::Blend) << "removing clip i drops the slot before it, keeps the one after";
    t.remove(0);
    EXPECT_EQ(t.clipCount(), 1);
    EXPECT_TRUE(t.transitions().empty());
    EXPECT_EQ(t.indexOf("clip-2"), 0);
    EXPECT_EQ(t.indexOf("clip-1"), -1);
}

TEST(TimelineEdit, MoveTrimDuplicateRename) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    Timeline t = test::walkWaveWalk(TransitionKind::Blend);
    t.move(0, 2);
    EXPECT_EQ(ids(t), (std::vector<std::string>{"clip-2", "clip-3", "clip-1"}));
    t.move(2, 0);
    EXPECT_EQ(ids(t), (std::vector<std::string>{"clip-1", "clip-2", "clip-3"}));
    t.trim(1, 10, 70);
    EXPECT_EQ(t.clip(1).trimmedFrames(), 60);
    const std::string copy = t.duplicate(1);
    EXPECT_EQ(t.indexOf(copy), 2);
    EXPECT_EQ(t.clip(2).name, "wave copy");
    EXPECT_EQ(t.clip(2).motion, t.clip(1).motion) << "a duplicate shares the motion";
    EXPECT_EQ(t.clip(2).trimFirst, 10);
    EXPECT_EQ(t.transitions().size(), 3u);
    t.rename(0, "first walk");
    EXPECT_EQ(t.clip(0).name, "first walk");
    EXPECT_NEAR(t.durationSeconds(), (90 + 60 + 60 + 90) / 30.0f - 3 * 15 / 30.0f, 1e-4f);
}

TEST(TimelineEdit, ErrorsNameTheClipAndChangeNothing) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    Timeline t = test::walkWaveWalk(TransitionKind::Blend);
    const std::vector<std::string> before = ids(t);

    std::string e = test::errorOf([&] { t.trim(1, 40, 30); });
    EXPECT_NE(e.find("clip 1 ('wave', id clip-2)"), std::string::npos) << e;
    EXPECT_NE(e.find("trim [40, 30)"), std::string::npos) << e;
    EXPECT_EQ(t.clip(1).trimFirst, 0);
    EXPECT_EQ(t.clip(1).trimLast, 90);

    e = test::errorOf([&] { t.trim(1, 0, 91); });
    EXPECT_NE(e.find("0..90"), std::string::npos) << e;

    e = test::errorOf([&] { t.add(clipOf(test::walkingMotion(test::cmuLikeCharacter(), 30, 30.0f), "cmu walk")); });
    EXPECT_NE(e.find("clip 3 ('cmu walk'"), std::string::npos) << e;
    EXPECT_NE(e.find("skeleton"), std::string::npos) << e;

    e = test::errorOf([&] { t.remove(7); });
    EXPECT_NE(e.find("no clip at index 7 (3 clips)"), std::string::npos) << e;

    e = test::errorOf([&] { t.move(0, 3); });
    EXPECT_NE(e.find("index 3"), std::string::npos) << e;

    Clip noMotion;
    noMotion.name = "empty";
    e = test::errorOf([&] { t.add(noMotion); });
    EXPECT_NE(e.find("('empty')"), std::string::npos) << e;
    EXPECT_NE(e.find("has no motion"), std::string::npos) << e;

    Clip dup = clipOf(test::walkingMotion(c, 30, 30.0f), "dup");
    dup.id = "clip-1";
    e = test::errorOf([&] { t.add(dup); });
    EXPECT_NE(e.find("id is already used"), std::string::npos) << e;

    Transition bad;
    bad.windowSeconds = -1.0f;
    e = test::errorOf([&] { t.setTransition(0, bad); });
    EXPECT_NE(e.find("transition 0"), std::string::npos) << e;
    e = test::errorOf([&] { t.setTransition(2, Transition{}); });
    EXPECT_NE(e.find("no transition 2"), std::string::npos) << e;

    e = test::errorOf([&] { t.replaceMotion(2, test::shared(test::walkingMotion(test::cmuLikeCharacter(), 30, 30.0f))); });
    EXPECT_NE(e.find("clip 2 ('walk again', id clip-3)"), std::string::npos) << e;

    EXPECT_EQ(ids(t), before);
    EXPECT_EQ(t.transitions().size(), 2u);
    EXPECT_EQ(test::errorOf([] { Timeline(0.0f); }).find("fps"), 10u);
}

TEST(TimelineEdit, ReplaceMotionResetsTrimAndClearsNeighbouringGeneratedWindows) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    Timeline t = test::walkWaveWalk(TransitionKind::Inbetween);
    Transition in = t.transition(0);
    in.generated = test::shared(test::walkingMotion(c, 15, 30.0f));
    t.setTransition(0, in);
    t.setTransition(1, in);
    t.trim(2, 5, 50);
    EXPECT_TRUE(t.transition(0).generated);
    EXPECT_FALSE(t.transition(1).generated) << "trimming clip 2 makes the window before it stale";
    t.setTransition(1, in);
    GenerationSettings s;
    s.prompt = "a person waves twice";
    s.seed = 9;
    t.replaceMotion(1, test::shared(test::wavingMotion(c, 60, 30.0f)), s);
    EXPECT_EQ(t.clip(1).trimLast, 60);
    ASSERT_TRUE(t.clip(1).settings);
    EXPECT_EQ(t.clip(1).settings->seed, 9u);
    EXPECT_FALSE(t.transition(0).generated);
    EXPECT_FALSE(t.transition(1).generated);
}

}  // namespace
}  // namespace momask::timeline
