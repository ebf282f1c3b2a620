// The Help menu's content: the example prompts (measured on the shipped model, one click into the
// prompt box) and About with the model's licence. The click runs StudioApp in-process on a headless
// GL context, the mouse fed to ImGui as the GLFW backend would.
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <nlohmann/json.hpp>

#include "HeadlessGl.h"
#include "ImGuiDriver.h"
#include "TestData.h"
#include "engine/util/AssetPaths.h"
#include "ui/AboutWindow.h"
#include "ui/ExamplePrompts.h"
#include "ui/ModelLicence.h"
#include "ui/StudioApp.h"

namespace {

namespace fs = std::filesystem;

const momask::ui::ExamplePrompt* listed(const std::vector<momask::ui::ExamplePrompt>& prompts, const std::string& text) {
    for (const momask::ui::ExamplePrompt& p : prompts)
        if (p.prompt == text) return &p;
    return nullptr;
}

}  // namespace

// The shipped list comes from the prompt checks: every prompt in it is one of them, at its duration.
TEST(ExamplePrompts, EveryShippedPromptIsAPromptCheck) {
    const std::vector<momask::ui::ExamplePrompt> prompts = momask::ui::loadExamplePrompts(momask::findAsset("prompts/example-prompts.json"));
    ASSERT_GE(prompts.size(), 10u);
    std::ifstream in(momask::findAsset("prompts/prompt-checks.json"));
    const nlohmann::json checks = nlohmann::json::parse(in);
    std::set<std::string> seen;
    for (const momask::ui::ExamplePrompt& p : prompts) {
        EXPECT_TRUE(seen.insert(p.prompt).second) << "listed twice: " << p.prompt;
        bool found = false;
        for (const nlohmann::json& c : checks)
            if (c.at("prompt") == p.prompt) {
                found = true;
                EXPECT_EQ(c.at("seconds").get<float>(), p.seconds) << p.prompt;
                EXPECT_EQ(c.at("category").get<std::string>(), p.category) << p.prompt;
            }
        EXPECT_TRUE(found) << "not a prompt check: " << p.prompt;
    }
}

TEST(ExamplePrompts, ABrokenListIsAnErrorNamingTheFile) {
    const fs::path file = momask::test::scratchDir() / "examples.json";
    std::ofstream(file) << R"({"prompts": [{"prompt": "a person waves"}]})";
    try {
        momask::ui::loadExamplePrompts(file);
        FAIL() << "a prompt without seconds was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

TEST(ExamplePrompts, AClickPutsThePromptAndItsDurationIntoThePromptBox) {
    momask::test::HeadlessGl gl;
    if (!gl.ok()) GTEST_SKIP() << gl.error();
    momask::test::ImGuiDriver input;
    momask::ui::StudioApp app(momask::ui::StudioOptions{});
    const auto ui = [&](double now) { app.frame(1.0f / 60.0f, now); };
    const std::vector<momask::ui::ExamplePrompt>& prompts = app.examplePrompts().prompts();
    ASSERT_FALSE(prompts.empty());
    app.promptSettings().seconds = 9.5f;   // no example is that long
    app.showExamplePrompts(true);
    input.frame(ui);
    input.frame(ui);
    const ImGuiWindow* window = ImGui::FindWindowByName("Example prompts");
    ASSERT_NE(window, nullptr);
    ASSERT_TRUE(window->Active) << "the window did not open";
    // Two rows of the table, 40 % and 75 % down the window.
    const std::string before = app.promptSettings().prompt;
    std::set<std::string> picked;
    for (const float down : {0.4f, 0.75f}) {
        input.click(ImVec2(window->Pos.x + window->Size.x * 0.3f, window->Pos.y + window->Size.y * down), ui);
        const momask::ui::PromptSettings& s = app.promptSettings();
        const momask::ui::ExamplePrompt* p = listed(prompts, s.prompt);
        ASSERT_NE(p, nullptr) << "the prompt box holds '" << s.prompt << "', not an example";
        EXPECT_FLOAT_EQ(s.seconds, p->seconds) << "the duration did not come with " << p->prompt;
        picked.insert(s.prompt);
    }
    EXPECT_EQ(picked.size(), 2u) << "two different rows gave the same prompt";
    EXPECT_EQ(picked.count(before), 0u);
    EXPECT_EQ(app.promptSettings().request().prompts.at(0), app.promptSettings().prompt) << "Generate would not use it";
}

TEST(About, NamesTheVersionTheModelAndTheDefaultWeightsLicence) {
    const fs::path shipped = momask::findAsset("models/default");
    EXPECT_NE(momask::ui::modelLicence(shipped).find("CC BY-NC 4.0"), std::string::npos) << momask::ui::modelLicence(shipped);
    std::string text;
    for (const std::string& paragraph : momask::ui::aboutText(shipped, true)) text += paragraph + "\n";
    EXPECT_NE(text.find("MoMask Studio 0."), std::string::npos) << text;
    EXPECT_NE(text.find(shipped.string()), std::string::npos) << text;
    EXPECT_NE(text.find("CC BY-NC 4.0"), std::string::npos) << text;
    EXPECT_NE(text.find("non-commercial"), std::string::npos) << text;
    EXPECT_NE(text.find("Bandai Namco"), std::string::npos) << text;
}

// Another model's About gives the licence sentence of its own MODEL.md (here as a fine-tune writes
// it), and none of the default weights' terms.
TEST(About, AnotherModelShowsItsOwnCardsLicence) {
    const fs::path dir = momask::test::scratchDir() / "tuned";
    fs::create_directories(dir);
    std::ofstream(dir / "MODEL.md") << "# tuned\n\nFine-tuned from `base` (its MODEL.md gives the parent's data, licence and\n"
                                       "training).\n\n- Licence: the local takes' own terms, plus the parent's (see its MODEL.md).\n";
    EXPECT_EQ(momask::ui::modelLicence(dir), "Licence: the local takes' own terms, plus the parent's (see its MODEL.md).");
    std::string text;
    for (const std::string& paragraph : momask::ui::aboutText(dir, false)) text += paragraph + "\n";
    EXPECT_NE(text.find("Licence: the local takes' own terms"), std::string::npos) << text;
    EXPECT_EQ(text.find("Bandai"), std::string::npos) << text;
    EXPECT_EQ(momask::ui::modelLicence(momask::test::scratchDir()), "") << "no MODEL.md, no licence";
}
