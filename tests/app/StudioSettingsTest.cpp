// The app's remembered layout and options: round trip, defaults, and bad files that do not stop it.
#include "ui/StudioSettings.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>

#include "TestData.h"
#include "engine/util/AtomicFile.h"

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

TEST(StudioSettings, RewritingSettingsComeBackAndTheApiKeyIsNeverWritten) {
    const auto file = test::scratchDir() / "settings.json";
    const char* old = std::getenv(rewrite::kApiKeyVariable);
    const std::string saved = old ? old : "";
    ::setenv(rewrite::kApiKeyVariable, "sk-never-on-disk-42", 1);
    StudioSettings s;
    EXPECT_FALSE(s.rewrite.enabled);   // off by default
    s.rewrite.enabled = true;
    s.rewrite.baseUrl = "http://192.168.1.5:11434/v1";
    s.rewrite.model = "qwen2.5:7b";
    s.rewrite.timeoutSeconds = 12.0;
    s.save(file);
    if (old) ::setenv(rewrite::kApiKeyVariable, saved.c_str(), 1);
    else ::unsetenv(rewrite::kApiKeyVariable);

    EXPECT_EQ(readFileBytes(file).find("sk-never-on-disk-42"), std::string::npos);
    std::string warning;
    const StudioSettings back = StudioSettings::load(file, warning);
    EXPECT_TRUE(warning.empty()) << warning;
    EXPECT_TRUE(back.rewrite.enabled);
    EXPECT_EQ(back.rewrite.baseUrl, "http://192.168.1.5:11434/v1");
    EXPECT_EQ(back.rewrite.model, "qwen2.5:7b");
    EXPECT_DOUBLE_EQ(back.rewrite.timeoutSeconds, 12.0);

    std::ofstream(file) << R"({"rewrite": {"timeout_seconds": 0}})";
    EXPECT_DOUBLE_EQ(StudioSettings::load(file, warning).rewrite.timeoutSeconds, 1.0);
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

// Found by the settings fuzzer (tests/fuzz/FuzzSettings.cpp): a number beyond its field's type was
// converted anyway (undefined behaviour; a float of 1e39 became infinity, which saves as null), and a
// file of 100 000 nested '[' overflowed the stack when a section was copied out of it. Now each is a
// warning naming the problem, and the defaults.
TEST(StudioSettings, NumbersBeyondTheirFieldAndDeepNestingAreWarningsNotCrashes) {
    const auto dir = test::scratchDir();
    const std::pair<std::string, std::string> cases[] = {
        {R"({"generate": {"seconds": 1e39}})", "\"seconds\": 1e+39 is out of range"},
        {R"({"panels": {"left": -1e300}})", "\"left\": -1e+300 is out of range"},
        {R"({"generate": {"seed": 1e10}})", "\"seed\": 10000000000.0 is out of range"},
        {R"({"generate": {"steps": 2147483648}})", "\"steps\": 2147483648 is out of range"},
        {R"({"generate": {"variants": -2147483649}})", "\"variants\": -2147483649 is out of range"},
        {"{\"panels\": " + std::string(100000, '[') + std::string(100000, ']') + "}", "nested deeper than 64 levels"},
        {"[1, 2]", "not a JSON object"},
    };
    for (const auto& [text, expected] : cases) {
        std::ofstream(dir / "odd.json", std::ios::trunc) << text;
        std::string warning;
        const StudioSettings s = StudioSettings::load(dir / "odd.json", warning);
        EXPECT_NE(warning.find("odd.json: settings ignored"), std::string::npos) << warning;
        EXPECT_NE(warning.find(expected), std::string::npos) << text.substr(0, 80) << " -> " << warning;
        EXPECT_FLOAT_EQ(s.prompt.seconds, PromptSettings{}.seconds);
        EXPECT_EQ(s.prompt.seed, PromptSettings{}.seed);
    }

    // The extremes that do fit are read (and survive a save), and a float field takes an integer.
    std::ofstream(dir / "edge.json", std::ios::trunc)
        << R"({"generate": {"seed": -2147483648, "steps": 2147483647.0, "seconds": 3e38, "guidance": 7}})";
    std::string warning;
    const StudioSettings edge = StudioSettings::load(dir / "edge.json", warning);
    EXPECT_TRUE(warning.empty()) << warning;
    EXPECT_EQ(edge.prompt.seed, -2147483647 - 1);
    EXPECT_EQ(edge.prompt.steps, 2147483647);
    EXPECT_FLOAT_EQ(edge.prompt.seconds, 3e38f);
    EXPECT_FLOAT_EQ(edge.prompt.guidance, 7.0f);
    edge.save(dir / "edge-saved.json");
    const StudioSettings back = StudioSettings::load(dir / "edge-saved.json", warning);
    EXPECT_TRUE(warning.empty()) << warning;
    EXPECT_EQ(back.prompt.seed, edge.prompt.seed);
    EXPECT_EQ(back.prompt.seconds, edge.prompt.seconds);
}

}  // namespace
}  // namespace momask::ui
