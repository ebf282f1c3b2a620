// The in-app file browser's model (no GL, no ImGui): listing, filters, navigation, typed paths,
// the overwrite check of Save mode and the places list.
#include "ui/FileBrowserModel.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "TestData.h"

namespace momask::ui {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& file, const std::string& text = "x") { std::ofstream(file) << text; }

FileDialogRequest request(FileDialogMode mode, const fs::path& folder) {
    FileDialogRequest r;
    r.mode = mode;
    r.folder = folder;
    r.filters = {{"BVH motion", {".bvh"}}, {"All files", {}}};
    return r;
}

std::vector<std::string> names(const FileBrowserModel& m) {
    std::vector<std::string> out;
    for (const FileBrowserModel::Entry& e : m.entries()) out.push_back(e.folder ? e.name + "/" : e.name);
    return out;
}

class FileBrowserModelTest : public testing::Test {
protected:
    void SetUp() override {
        dir = fs::weakly_canonical(test::scratchDir());
        fs::create_directories(dir / "takes");
        fs::create_directories(dir / "Zoo");
        fs::create_directories(dir / ".hidden");
        touch(dir / "walk.bvh", "0123456789");
        touch(dir / "Jump.BVH");
        touch(dir / "apple.bvh");
        touch(dir / "notes.txt");
        touch(dir / ".secret.bvh");
        touch(dir / "takes" / "run.bvh");
    }
    fs::path dir;
};

TEST_F(FileBrowserModelTest, ListsFoldersFirstThenMatchingFilesByNameIgnoringCase) {
    FileBrowserModel m(request(FileDialogMode::Open, dir));
    EXPECT_EQ(m.folder(), dir);
    EXPECT_EQ(names(m), (std::vector<std::string>{"takes/", "Zoo/", "apple.bvh", "Jump.BVH", "walk.bvh"}));
    EXPECT_EQ(m.entries().back().bytes, 10u);
    m.setFilter(1);   // All files
    EXPECT_EQ(names(m), (std::vector<std::string>{"takes/", "Zoo/", "apple.bvh", "Jump.BVH", "notes.txt", "walk.bvh"}));
}

TEST_F(FileBrowserModelTest, NavigatesIntoFoldersAndUp) {
    FileBrowserModel m(request(FileDialogMode::Open, dir));
    EXPECT_FALSE(m.submit("takes"));   // a folder is entered, nothing chosen
    EXPECT_EQ(m.folder(), dir / "takes");
    EXPECT_EQ(names(m), (std::vector<std::string>{"run.bvh"}));
    EXPECT_TRUE(m.up());
    EXPECT_EQ(m.folder(), dir);
    EXPECT_FALSE(m.enter(dir / "missing"));
    EXPECT_NE(m.error().find("missing"), std::string::npos);
    EXPECT_EQ(m.folder(), dir) << "a failed enter keeps the folder";
    EXPECT_FALSE(m.enter(dir / "walk.bvh")) << "a file is not a folder";
}

TEST_F(FileBrowserModelTest, TypedPathsOpenExistingFilesOnly) {
    FileBrowserModel m(request(FileDialogMode::Open, dir / "takes"));
    EXPECT_TRUE(m.submit((dir / "walk.bvh").string())) << "an absolute path";
    EXPECT_EQ(m.chosen(), dir / "walk.bvh");

    FileBrowserModel relative(request(FileDialogMode::Open, dir / "takes"));
    EXPECT_TRUE(relative.submit("../apple.bvh"));
    EXPECT_EQ(relative.chosen(), dir / "apple.bvh");

    FileBrowserModel missing(request(FileDialogMode::Open, dir));
    EXPECT_FALSE(missing.submit("nope.bvh"));
    EXPECT_FALSE(missing.chosen());
    EXPECT_NE(missing.error().find("nope.bvh"), std::string::npos);
    EXPECT_FALSE(missing.submit(""));
    EXPECT_FALSE(missing.error().empty());

    FileBrowserModel typedFolder(request(FileDialogMode::Open, dir / "takes"));
    EXPECT_FALSE(typedFolder.submit((dir / "Zoo").string()));
    EXPECT_EQ(typedFolder.folder(), dir / "Zoo");
}

TEST_F(FileBrowserModelTest, HomeIsExpandedInTypedPaths) {
    const char* old = std::getenv("HOME");
    const std::string saved = old ? old : "";
    ::setenv("HOME", dir.c_str(), 1);
    FileBrowserModel m(request(FileDialogMode::Open, dir / "takes"));
    const bool chosen = m.submit("~/walk.bvh");
    ::setenv("HOME", saved.c_str(), 1);
    EXPECT_TRUE(chosen);
    EXPECT_EQ(m.chosen(), dir / "walk.bvh");
}

TEST_F(FileBrowserModelTest, SaveAddsTheFilterExtensionAndAsksBeforeOverwriting) {
    FileBrowserModel fresh(request(FileDialogMode::Save, dir));
    EXPECT_TRUE(fresh.submit("new"));
    EXPECT_EQ(fresh.chosen(), dir / "new.bvh") << "the selected filter's extension is added";

    FileBrowserModel existing(request(FileDialogMode::Save, dir));
    EXPECT_FALSE(existing.submit("walk"));
    ASSERT_TRUE(existing.overwritePending());
    EXPECT_EQ(*existing.overwritePending(), dir / "walk.bvh");
    EXPECT_FALSE(existing.chosen()) << "nothing is chosen before the user confirms";
    existing.cancelOverwrite();
    EXPECT_FALSE(existing.overwritePending());
    EXPECT_FALSE(existing.chosen());
    EXPECT_FALSE(existing.submit("walk.bvh"));
    existing.confirmOverwrite();
    EXPECT_EQ(existing.chosen(), dir / "walk.bvh");

    FileBrowserModel badFolder(request(FileDialogMode::Save, dir));
    EXPECT_FALSE(badFolder.submit("no/such/folder/x.bvh"));
    EXPECT_NE(badFolder.error().find("no such folder"), std::string::npos);
    FileBrowserModel onFolder(request(FileDialogMode::Save, dir));
    EXPECT_FALSE(onFolder.submit("takes"));
    EXPECT_EQ(onFolder.folder(), dir / "takes") << "a typed folder is entered in Save mode too";
}

TEST_F(FileBrowserModelTest, StartsInTheWorkingFolderWhenTheRequestedOneIsMissing) {
    FileBrowserModel m(request(FileDialogMode::Open, dir / "gone"));
    EXPECT_EQ(m.folder(), fs::weakly_canonical(fs::current_path()));
    EXPECT_TRUE(m.error().empty());
}

TEST_F(FileBrowserModelTest, PlacesAreHomeWorkingFolderAndRecentFoldersOnceEach) {
    const char* old = std::getenv("HOME");
    const std::string saved = old ? old : "";
    ::setenv("HOME", (dir / "Zoo").c_str(), 1);
    const std::vector<FileBrowserModel::Place> places =
        FileBrowserModel::placesFor({dir / "takes" / "run.bvh", dir / "walk.bvh", dir / "takes" / "other.momask", dir / "gone" / "x.bvh"});
    ::setenv("HOME", saved.c_str(), 1);
    ASSERT_EQ(places.size(), 4u);
    EXPECT_EQ(places[0].label, "Home");
    EXPECT_EQ(places[0].folder, dir / "Zoo");
    EXPECT_EQ(places[1].label, "Working folder");
    EXPECT_EQ(places[2].folder, dir / "takes");
    EXPECT_EQ(places[2].label, "takes");
    EXPECT_EQ(places[3].folder, dir) << "each folder once; a missing one left out";
}

}  // namespace
}  // namespace momask::ui
