// The app's remembered layout and options: round trip, defaults, and bad files that do not stop it.
#include "ui/StudioSettings.h"

#include <gtest/gtest.h>

#include <fstream>

#include "TestData.h"

namespace momask::ui {
namespace {

TEST(StudioSettings, SavedSettingsComeBack) {
    const auto file = test::scratchDir() / "settings.json";
    StudioSettings s;
    s.panels.left = 420.0f;
    s.panels.bottom = 200.0f;
    s.view.sideBySide = false;
    s.view.contacts = false;
    s.prompt.seconds = 7.5f;
    s.prompt.variants = 3;
    s.save(file);
    std::string warning;
    const StudioSettings back = StudioSettings::load(file, warning);
    EXPECT_TRUE(warning.empty()) << warning;
    EXPECT_FLOAT_EQ(back.panels.left, 420.0f);
    EXPECT_FLOAT_EQ(back.panels.bottom, 200.0f);
    EXPECT_FALSE(back.view.sideBySide);
    EXPECT_FALSE(back.view.contacts);
    EXPECT_TRUE(back.view.character);
    EXPECT_FLOAT_EQ(back.prompt.seconds, 7.5f);
    EXPECT_EQ(back.prompt.variants, 3);
}

TEST(StudioSettings, MissingFileGivesDefaultsSilently) {
    std::string warning;
    const StudioSettings s = StudioSettings::load(test::scratchDir() / "none.json", warning);
    EXPECT_TRUE(warning.empty());
    EXPECT_FLOAT_EQ(s.panels.left, PanelSizes{}.left);
}

TEST(StudioSettings, BrokenFileIsReportedAndIgnoredAndOutOfRangeSizesAreClamped) {
    const auto dir = test::scratchDir();
    std::ofstream(dir / "broken.json") << "{\"panels\": {\"left\": ";
    std::string warning;
    const StudioSettings s = StudioSettings::load(dir / "broken.json", warning);
    EXPECT_NE(warning.find("broken.json"), std::string::npos) << warning;
    EXPECT_FLOAT_EQ(s.panels.left, PanelSizes{}.left);

    std::ofstream(dir / "wide.json") << R"({"panels": {"left": 5000, "right": 1}, "future": {"x": 1}})";
    warning.clear();
    const StudioSettings w = StudioSettings::load(dir / "wide.json", warning);
    EXPECT_TRUE(warning.empty()) << warning;
    EXPECT_FLOAT_EQ(w.panels.left, 900.0f);
    EXPECT_FLOAT_EQ(w.panels.right, 160.0f);

    std::ofstream(dir / "typed.json") << R"({"view": {"trail": "yes"}})";
    const StudioSettings t = StudioSettings::load(dir / "typed.json", warning);
    EXPECT_NE(warning.find("typed.json"), std::string::npos);
    EXPECT_TRUE(t.view.trail);
}

}  // namespace
}  // namespace momask::ui
