#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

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
