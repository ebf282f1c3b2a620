// The one walk over a folder of takes: recursive, linked files followed but kept at their own path,
// linked and dot folders left out, ".bvh" in any case.
#include "engine/data/FilesUnder.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/util/AtomicFile.h"

namespace momask::data {
namespace {

namespace fs = std::filesystem;

TEST(FilesUnder, ListsTakesInAnyCaseFollowsLinksAndSkipsDotFolders) {
    const fs::path scratch = test::scratchDir(), root = scratch / "takes";
    for (const char* file : {"b/walk.bvh", "a/RUN.BVH", "a/run.txt", ".trash/old.bvh", "c/.hidden.bvh"})
        writeFileAtomically(root / file, "x");
    writeFileAtomically(scratch / "elsewhere" / "bow.bvh", "x");
    fs::create_symlink(scratch / "elsewhere" / "bow.bvh", root / "b" / "linked.bvh");
    fs::create_directory_symlink(scratch / "elsewhere", root / "linked-folder");

    std::vector<std::string> takes;
    for (const fs::path& take : bvhTakesUnder(root)) takes.push_back(take.generic_string());
    EXPECT_EQ(takes, (std::vector<std::string>{"a/RUN.BVH", "b/linked.bvh", "b/walk.bvh", "c/.hidden.bvh"}))
        << "a dot file is a take, a dot folder is not entered; a linked file keeps its own path";
    EXPECT_EQ(filesUnder(root).size(), 5u);
    EXPECT_TRUE(isBvhFile("x.Bvh"));
    EXPECT_FALSE(isBvhFile("x.bvh.txt"));
    EXPECT_TRUE(hasExtension("labels.JSON", ".json"));
    EXPECT_FALSE(hasExtension("labels.json", ".jso"));
}

TEST(FilesUnder, AFolderThatCannotBeListedIsNamed) {
    const fs::path missing = test::scratchDir() / "missing";
    const std::string message = test::errorOf([&] { filesUnder(missing); });
    EXPECT_NE(message.find(missing.string() + ": cannot list the folder"), std::string::npos) << message;
}

}  // namespace
}  // namespace momask::data
