// The app's timeline: edits through the undo stack, project open/save, autosave and recovery, and
// model results that arrive after the user changed the timeline.
#include "ui/TimelineController.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/timeline/Autosave.h"

namespace momask::ui {
namespace {

using Kind = TimelineAction::Kind;

TimelineAction act(Kind kind, int clip = -1) {
    TimelineAction a;
    a.kind = kind;
    a.clip = clip;
    return a;
}

class TimelineControllerTest : public testing::Test {
protected:
    void addWalk(TimelineController& c, int frames) {
        const motion::Motion walk = test::walkingMotion(test::bandaiLikeCharacter(), frames, 30.0f);
        c.apply(act(Kind::AddCurrent), &walk, "walk", std::nullopt);
    }
    Notifications notes;
};

TEST_F(TimelineControllerTest, EditsAreUndoableAndRenderTheTrack) {
    TimelineController c(notes, {});
    addWalk(c, 60);
    addWalk(c, 90);
    ASSERT_EQ(c.timeline().clipCount(), 2);
    ASSERT_NE(c.rendered(), nullptr);
    const int before = c.rendered()->motion.frameCount();
    TimelineAction trim = act(Kind::Trim, 1);
    trim.first = 0;
    trim.last = 45;
    c.apply(trim, nullptr, "", std::nullopt);
    EXPECT_EQ(c.rendered()->motion.frameCount(), before - 45);
    c.apply(act(Kind::MoveLeft, 1), nullptr, "", std::nullopt);
    EXPECT_EQ(c.timeline().clip(0).trimmedFrames(), 45);
    c.undo();
    c.undo();
    EXPECT_EQ(c.rendered()->motion.frameCount(), before);
    c.redo();
    EXPECT_EQ(c.rendered()->motion.frameCount(), before - 45);
    EXPECT_TRUE(c.modified());
}

TEST_F(TimelineControllerTest, BadEditsAreNotificationsAndChangeNothing) {
    TimelineController c(notes, {});
    addWalk(c, 60);
    const int revision = c.revision();
    TimelineAction trim = act(Kind::Trim, 0);
    trim.first = 50;
    trim.last = 500;
    c.apply(trim, nullptr, "", std::nullopt);
    EXPECT_EQ(c.revision(), revision);
    EXPECT_EQ(notes.recent().back().first, Notifications::Kind::Error);
}

TEST_F(TimelineControllerTest, SaveOpenAndAutosaveRecovery) {
    const auto dir = test::scratchDir();
    {
        TimelineController c(notes, dir);
        addWalk(c, 60);
        addWalk(c, 40);
        timeline::CharacterBinding binding;
        binding.file = "characters/cmu.glb";   // relative to the project
        binding.centimetresPerUnit = 1.0f;
        binding.jointMap = {{"LeftHip", "UpperLeg_L"}};
        ASSERT_TRUE(c.save(dir / "p.momask", binding));
        EXPECT_FALSE(c.modified());
        c.clear();
        addWalk(c, 30);
        c.autosaveIfDue(100.0);   // an unsaved timeline (clear() forgot the project path)
    }
    ASSERT_TRUE(std::filesystem::exists(timeline::autosavePath(std::nullopt, dir)));
    TimelineController next(notes, dir);
    next.recoverAutosave();
    EXPECT_EQ(next.timeline().clipCount(), 1) << "the unsaved timeline of the last session is back";
    TimelineController opened(notes, dir);
    std::optional<timeline::CharacterBinding> character;
    ASSERT_TRUE(opened.open(dir / "p.momask", character));
    EXPECT_EQ(opened.timeline().clipCount(), 2);
    ASSERT_TRUE(character.has_value()) << "the character and its mapping are saved with the project";
    EXPECT_EQ(character->file, dir / "characters/cmu.glb");
    EXPECT_FLOAT_EQ(character->centimetresPerUnit, 1.0f);
    EXPECT_EQ(character->jointMap.at("LeftHip"), "UpperLeg_L");
    EXPECT_FALSE(opened.open(dir / "missing.momask", character));
    EXPECT_EQ(opened.timeline().clipCount(), 2) << "a failed open keeps the timeline";
}

TEST_F(TimelineControllerTest, AResultForARemovedClipIsDropped) {
    TimelineController c(notes, {});
    addWalk(c, 60);
    addWalk(c, 60);
    TimelineAction regenerate = act(Kind::Regenerate, 1);
    regenerate.text = "a person waves";
    PendingTimelineEdit pending;
    ASSERT_TRUE(c.taskFor(regenerate, PromptSettings{}, pending));
    c.apply(act(Kind::Remove, 1), nullptr, "", std::nullopt);
    generate::GenerationResult result;
    result.motions.push_back({0, 0, test::wavingMotion(test::bandaiLikeCharacter(), 60, 30.0f)});
    c.finish(pending, result);
    EXPECT_EQ(c.timeline().clipCount(), 1);
    EXPECT_NE(notes.recent().back().second.find("removed"), std::string::npos);

    // Not removed: the result replaces the clip, undoably.
    addWalk(c, 60);
    regenerate.clip = 1;
    ASSERT_TRUE(c.taskFor(regenerate, PromptSettings{}, pending));
    c.finish(pending, result);
    EXPECT_EQ(c.timeline().clip(1).settings->prompt, "a person waves");
    c.undo();
    EXPECT_FALSE(c.timeline().clip(1).settings.has_value());
}

}  // namespace
}  // namespace momask::ui
