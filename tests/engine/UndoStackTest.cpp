// Undo/redo of timeline edits: sequences, the redo branch, failed edits, the depth limit, saved state,
// and that snapshots share motions instead of copying frames.
#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/TimelineFixtures.h"
#include "engine/timeline/UndoStack.h"
#include "engine/util/Error.h"

namespace momask::timeline {
namespace {

TEST(UndoStack, UndoRedoSequence) {
    UndoStack stack(test::walkWaveWalk(TransitionKind::Blend));
    EXPECT_FALSE(stack.canUndo());
    EXPECT_FALSE(stack.modified());
    stack.apply("trim wave", [](Timeline& t) { t.trim(1, 10, 60); });
    stack.apply("remove first", [](Timeline& t) { t.remove(0); });
    stack.apply("duplicate", [](Timeline& t) { t.duplicate(0); });
    EXPECT_EQ(stack.current().clipCount(), 3);
    EXPECT_EQ(stack.undoLabel(), "duplicate");
    EXPECT_TRUE(stack.modified());

    EXPECT_EQ(stack.undo().clipCount(), 2);
    EXPECT_EQ(stack.undo().clipCount(), 3);
    EXPECT_EQ(stack.current().clip(0).name, "walk");
    EXPECT_EQ(stack.current().clip(1).trimFirst, 10);
    EXPECT_EQ(stack.undo().clip(1).trimFirst, 0);
    EXPECT_FALSE(stack.canUndo());
    EXPECT_FALSE(stack.modified());
    EXPECT_NE(test::errorOf([&] { stack.undo(); }).find("nothing to undo"), std::string::npos);

    EXPECT_EQ(stack.redoLabel(), "trim wave");
    EXPECT_EQ(stack.redo().clip(1).trimFirst, 10);
    EXPECT_EQ(stack.redo().clipCount(), 2);
    EXPECT_EQ(stack.redoDepth(), 1);
    // A new edit drops the redo branch.
    stack.apply("rename", [](Timeline& t) { t.rename(0, "wave!"); });
    EXPECT_FALSE(stack.canRedo());
    EXPECT_EQ(stack.undoDepth(), 3);
    EXPECT_EQ(stack.undo().clip(0).name, "wave");
    EXPECT_EQ(stack.redo().clip(0).name, "wave!");
}

TEST(UndoStack, AFailedEditPushesNothing) {
    UndoStack stack(test::walkWaveWalk(TransitionKind::Blend));
    EXPECT_THROW(stack.apply("bad trim", [](Timeline& t) { t.trim(1, 50, 40); }), Error);
    EXPECT_FALSE(stack.canUndo());
    EXPECT_EQ(stack.current().clip(1).trimLast, 90);
}

TEST(UndoStack, DepthLimitForgetsTheOldestAndSnapshotsShareMotions) {
    UndoStack stack(test::walkWaveWalk(TransitionKind::Blend), 5);
    const auto motion = stack.current().clip(0).motion;
    for (int i = 0; i < 12; ++i) stack.apply("trim " + std::to_string(i), [i](Timeline& t) { t.trim(0, i, 80); });
    EXPECT_EQ(stack.undoDepth(), 5);
    for (int i = 0; i < 5; ++i) stack.undo();
    EXPECT_FALSE(stack.canUndo());
    EXPECT_EQ(stack.current().clip(0).trimFirst, 6);
    EXPECT_EQ(stack.current().clip(0).motion.get(), motion.get()) << "snapshots share the motion";
    EXPECT_EQ(motion.use_count(), 1 + 6) << "one owner per snapshot plus ours, no copies of frames";
}

TEST(UndoStack, SavedStateFollowsUndo) {
    UndoStack stack(test::walkWaveWalk(TransitionKind::Blend));
    stack.apply("a", [](Timeline& t) { t.rename(0, "a"); });
    stack.markSaved();
    EXPECT_FALSE(stack.modified());
    stack.undo();
    EXPECT_TRUE(stack.modified());
    stack.redo();
    EXPECT_FALSE(stack.modified());
    stack.reset(Timeline(24.0f));
    EXPECT_FALSE(stack.canUndo());
    EXPECT_FALSE(stack.modified());
    EXPECT_EQ(stack.current().fps(), 24.0f);
}

}  // namespace
}  // namespace momask::timeline
