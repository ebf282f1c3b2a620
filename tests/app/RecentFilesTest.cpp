// The File menu's Open Recent list: at most 10, most recent first, each file once, and kept in the
// settings file, whose bad contents never stop the app.
#include "ui/RecentFiles.h"

#include <gtest/gtest.h>

#include <fstream>

#include "TestData.h"
#include "ui/StudioSettings.h"

namespace momask::ui {
namespace {

namespace fs = std::filesystem;

TEST(RecentFiles, KeepsTheLastTenMostRecentFirstEachOnce) {
    RecentFiles r;
    for (int i = 0; i < 12; ++i) r.add("/p/f" + std::to_string(i) + ".momask");
    ASSERT_EQ(r.files().size(), RecentFiles::kMax);
    EXPECT_EQ(r.files().front(), fs::path("/p/f11.momask"));
    EXPECT_EQ(r.files().back(), fs::path("/p/f2.momask"));
    r.add("/p/./x/../f5.momask");   // the same file, written another way, moves up
    EXPECT_EQ(r.files().size(), RecentFiles::kMax);
    EXPECT_EQ(r.files().front(), fs::path("/p/f5.momask"));
    EXPECT_EQ(std::count(r.files().begin(), r.files().end(), fs::path("/p/f5.momask")), 1);
    r.remove("/p/f5.momask");
    EXPECT_EQ(r.files().front(), fs::path("/p/f11.momask"));
    r.add("relative.bvh");
    EXPECT_TRUE(r.files().front().is_absolute());
}

TEST(RecentFiles, ArePersistedInTheSettings) {
    const fs::path file = test::scratchDir() / "settings.json";
    StudioSettings s;
    s.recent.add("/a/one.momask");
    s.recent.add("/b/two.bvh");
    s.save(file);
    std::string warning;
    const StudioSettings back = StudioSettings::load(file, warning);
    EXPECT_TRUE(warning.empty()) << warning;
    EXPECT_EQ(back.recent.files(), (std::vector<fs::path>{"/b/two.bvh", "/a/one.momask"}));
}

TEST(RecentFiles, BadEntriesInTheSettingsAreSkippedAndTheRestLoads) {
    const fs::path dir = test::scratchDir();
    std::ofstream(dir / "entries.json") << R"({"panels": {"left": 400}, "recent_files": ["/a/x.momask", 5, null, {"p": 1}, "", "/a/x.momask", "/b/y.bvh"]})";
    std::string warning;
    const StudioSettings s = StudioSettings::load(dir / "entries.json", warning);
    EXPECT_TRUE(warning.empty()) << warning;
    EXPECT_EQ(s.recent.files(), (std::vector<fs::path>{"/a/x.momask", "/b/y.bvh"}));
    EXPECT_FLOAT_EQ(s.panels.left, 400.0f);

    std::ofstream(dir / "notalist.json") << R"({"recent_files": "/a/x.momask", "panels": {"left": 410}})";
    const StudioSettings n = StudioSettings::load(dir / "notalist.json", warning);
    EXPECT_TRUE(n.recent.files().empty());
    EXPECT_FLOAT_EQ(n.panels.left, 410.0f) << "a recent list of the wrong type does not cost the other settings";

    std::string many = R"({"recent_files": [)";
    for (int i = 0; i < 40; ++i) many += (i ? ",\"/m/f" : "\"/m/f") + std::to_string(i) + ".bvh\"";
    std::ofstream(dir / "many.json") << many + "]}";
    const StudioSettings m = StudioSettings::load(dir / "many.json", warning);
    ASSERT_EQ(m.recent.files().size(), RecentFiles::kMax);
    EXPECT_EQ(m.recent.files().front(), fs::path("/m/f0.bvh")) << "the file's order is kept: first is most recent";

    std::ofstream(dir / "broken.json") << R"({"recent_files": ["/a/x.momask")";
    std::string brokenWarning;
    const StudioSettings b = StudioSettings::load(dir / "broken.json", brokenWarning);
    EXPECT_FALSE(brokenWarning.empty()) << "a file that is not JSON is reported";
    EXPECT_TRUE(b.recent.files().empty());
}

}  // namespace
}  // namespace momask::ui
