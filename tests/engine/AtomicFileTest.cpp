#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include "TestData.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"
#include "engine/util/StagedFolder.h"

using namespace momask;

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporary) {
    const auto dir = test::scratchDir();
    const auto file = dir / "sub" / "out.txt";
    writeFileAtomically(file, "first");
    writeFileAtomically(file, {std::string_view("sec"), std::string_view("ond")});
    EXPECT_EQ(readFileBytes(file), "second");
    EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
}

TEST(AtomicFile, AFailedWriteKeepsThePreviousFile) {
    const auto dir = test::scratchDir();
    const auto file = dir / "keep.txt";
    writeFileAtomically(file, "good");
    // The temporary name is taken by a folder: the write fails before touching the file.
    std::filesystem::create_directories(file.string() + ".tmp");
    EXPECT_THROW(writeFileAtomically(file, "bad"), Error);
    EXPECT_EQ(readFileBytes(file), "good");
}

TEST(AtomicFile, ReadingAMissingFileNamesIt) {
    try {
        readFileBytes("/nonexistent/x.bin");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/x.bin"), std::string::npos);
    }
}

// StagedFolder: the output folder appears whole at commit(), or not at all.
TEST(StagedFolder, CommitRenamesThePartialFolderIntoPlace) {
    const std::filesystem::path dir = test::scratchDir(), out = dir / "new" / "model";
    StagedFolder staged(out);
    EXPECT_EQ(staged.path().parent_path(), out.parent_path());
    EXPECT_EQ(staged.path(), stagedFolderPath(out));
    EXPECT_EQ(staged.path().filename().string().rfind(".model.partial-", 0), 0u) << staged.path();
    ASSERT_TRUE(std::filesystem::is_directory(staged.path()));
    EXPECT_FALSE(std::filesystem::exists(out));
    writeFileAtomically(staged.path() / "a" / "b.txt", "inside");
    staged.commit();
    EXPECT_TRUE(staged.committed());
    EXPECT_EQ(readFileBytes(out / "a" / "b.txt"), "inside");
    EXPECT_FALSE(std::filesystem::exists(stagedFolderPath(out)));
}

TEST(StagedFolder, WithoutCommitTheDestructorRemovesEverything) {
    const std::filesystem::path dir = test::scratchDir(), out = dir / "data";
    std::filesystem::path partial;
    try {
        StagedFolder staged(out);
        partial = staged.path();
        writeFileAtomically(staged.path() / "half.bin", "half");
        throw Error("the job failed");
    } catch (const Error&) {
    }
    EXPECT_FALSE(partial.empty());
    EXPECT_FALSE(std::filesystem::exists(partial));
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_TRUE(std::filesystem::is_empty(dir));
    StagedFolder again(out);   // the rerun is not blocked
    again.commit();
    EXPECT_TRUE(std::filesystem::is_directory(out));
}

TEST(StagedFolder, AnExistingTargetIsRefusedWithItsNameAnEmptyFolderIsNot) {
    const std::filesystem::path dir = test::scratchDir(), out = dir / "taken", empty = dir / "empty";
    writeFileAtomically(out / "keep.txt", "mine");
    const std::string message = test::errorOf([&] { StagedFolder staged(out, "choose another --out"); });
    EXPECT_EQ(message, out.string() + ": already exists; choose another --out");
    EXPECT_EQ(readFileBytes(out / "keep.txt"), "mine");
    EXPECT_FALSE(std::filesystem::exists(stagedFolderPath(out)));
    writeFileAtomically(dir / "file", "x");
    EXPECT_NE(test::errorOf([&] { StagedFolder staged(dir / "file"); }).find("already exists"), std::string::npos);

    std::filesystem::create_directories(empty);
    StagedFolder staged(empty.string() + "/");   // a trailing separator names the same folder
    writeFileAtomically(staged.path() / "x.txt", "x");
    staged.commit();
    EXPECT_EQ(readFileBytes(empty / "x.txt"), "x");
}

// A run killed outright leaves its partial folder; the next run for the same folder removes it once
// that process is gone, and leaves those of live processes and of other folders alone.
TEST(StagedFolder, ThePartialFolderOfAKilledRunIsRemovedByTheNextRun) {
    const std::filesystem::path dir = test::scratchDir(), out = dir / "model";
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ASSERT_GT(child, 0);
    ASSERT_EQ(::waitpid(child, nullptr, 0), child);   // reaped: no process has this id now
    const std::filesystem::path dead = dir / (".model.partial-" + std::to_string(child));
    const std::filesystem::path live = dir / (".model.partial-" + std::to_string(::getppid()));
    const std::filesystem::path other = dir / (".other.partial-" + std::to_string(child));
    for (const auto& p : {dead, live, other}) writeFileAtomically(p / "half.bin", "half");

    StagedFolder staged(out);
    EXPECT_FALSE(std::filesystem::exists(dead));
    EXPECT_TRUE(std::filesystem::exists(live / "half.bin"));
    EXPECT_TRUE(std::filesystem::exists(other / "half.bin"));
    staged.commit();
    EXPECT_TRUE(std::filesystem::is_directory(out));
}
