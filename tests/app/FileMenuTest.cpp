// The File menu driven as a user would, StudioApp in-process on a headless GL context: Ctrl+O, a
// path typed into the in-app browser and Enter; Ctrl+Shift+S and a new name; Open Recent; the files
// on disk, the window title, the recent list in the settings file, and Quit asking about unsaved
// changes.
#include "ui/StudioApp.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>   // the key codes only
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "HeadlessGl.h"
#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/timeline/ProjectFile.h"
#include "ui/FileMenu.h"

namespace momask::ui {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& file) {
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A headless GL context and an ImGui context whose input the test sets itself (no backend reads a
// real keyboard): keys are indexed by GLFW codes, as the app's GLFW backend does.
class Harness {
public:
    Harness() {
        if (!gl_.ok()) return;
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(1280, 720);
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
        const std::pair<ImGuiKey, int> keys[] = {
            {ImGuiKey_Tab, GLFW_KEY_TAB},         {ImGuiKey_LeftArrow, GLFW_KEY_LEFT}, {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
            {ImGuiKey_UpArrow, GLFW_KEY_UP},      {ImGuiKey_DownArrow, GLFW_KEY_DOWN}, {ImGuiKey_Home, GLFW_KEY_HOME},
            {ImGuiKey_End, GLFW_KEY_END},         {ImGuiKey_Delete, GLFW_KEY_DELETE},  {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
            {ImGuiKey_Space, GLFW_KEY_SPACE},     {ImGuiKey_Enter, GLFW_KEY_ENTER},    {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
            {ImGuiKey_A, GLFW_KEY_A},             {ImGuiKey_C, GLFW_KEY_C},            {ImGuiKey_V, GLFW_KEY_V},
            {ImGuiKey_X, GLFW_KEY_X},             {ImGuiKey_Y, GLFW_KEY_Y},            {ImGuiKey_Z, GLFW_KEY_Z}};
        for (const auto& [named, code] : keys) io.KeyMap[named] = code;
    }
    ~Harness() {
        if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
    }
    bool ready() const { return gl_.ok(); }
    const std::string& error() const { return gl_.error(); }

    void frames(StudioApp& app, int n = 1) {
        for (int i = 0; i < n; ++i) {
            ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
            ImGui::NewFrame();
            app.frame(1.0f / 60.0f, now_ += 1.0 / 60.0);
            ImGui::Render();
        }
    }
    // `key` (a GLFW code) down for one frame with the modifiers, then up.
    void press(StudioApp& app, int key, bool ctrl = false, bool shift = false) {
        ImGuiIO& io = ImGui::GetIO();
        io.KeyCtrl = ctrl;
        io.KeyShift = shift;
        io.KeysDown[key] = true;
        frames(app);
        io.KeysDown[key] = false;
        io.KeyCtrl = io.KeyShift = false;
        frames(app);
    }
    void type(StudioApp& app, const std::string& text) {
        ImGui::GetIO().AddInputCharactersUTF8(text.c_str());
        frames(app);
    }

private:
    test::HeadlessGl gl_;
    double now_ = 0.0;
};

timeline::Project threeClips() {
    const auto c = test::bandaiLikeCharacter();
    timeline::Project project;
    for (const auto& m : {test::walkingMotion(c, 60, 30.0f), test::wavingMotion(c, 45, 30.0f), test::walkingMotion(c, 30, 30.0f)})
        project.timeline.add(timeline::Clip::fromMotion(std::make_shared<const motion::Motion>(m), "clip"));
    return project;
}

TEST(FileMenu, OpenSaveAsAndOpenRecentThroughTheInAppBrowser) {
    Harness ui;
    if (!ui.ready()) GTEST_SKIP() << ui.error();
    ::setenv("MOMASK_FILE_DIALOG", "inapp", 1);
    const fs::path dir = fs::weakly_canonical(test::scratchDir());
    fs::create_directories(dir / "projects");
    timeline::saveProject(threeClips(), dir / "projects" / "three.momask");
    const fs::path settings = dir / "config" / "settings.json";

    {
        StudioApp app(StudioOptions{{}, 1, settings});
        ui.frames(app, 2);
        EXPECT_EQ(app.fileMenu().windowTitle(), "Untitled - MoMask Studio");

        // Open...: Ctrl+O, the path typed into the browser's field, Enter.
        ui.press(app, GLFW_KEY_O, true);
        ASSERT_TRUE(app.fileMenu().chooser().browser().isOpen()) << "Ctrl+O opens the in-app browser";
        ui.frames(app, 2);
        ui.type(app, (dir / "projects").string());
        ui.press(app, GLFW_KEY_ENTER);   // a folder: the browser goes there
        ASSERT_TRUE(app.fileMenu().chooser().browser().isOpen());
        EXPECT_EQ(app.fileMenu().chooser().browser().model()->folder(), dir / "projects");
        ASSERT_EQ(app.fileMenu().chooser().browser().model()->entries().size(), 1u);
        ui.frames(app, 2);   // the field takes the keyboard again
        ui.type(app, "three.momask");
        ui.press(app, GLFW_KEY_ENTER);
        ASSERT_FALSE(app.fileMenu().chooser().isOpen()) << app.fileMenu().chooser().browser().model()->error();
        ASSERT_EQ(app.timeline().projectPath(), dir / "projects" / "three.momask");
        EXPECT_EQ(app.timeline().timeline().clipCount(), 3);
        EXPECT_EQ(app.fileMenu().windowTitle(), "three.momask - MoMask Studio");

        // Save As...: Ctrl+Shift+S; the suggested name is selected, so typing replaces it.
        ui.press(app, GLFW_KEY_S, true, true);
        ASSERT_TRUE(app.fileMenu().chooser().browser().isOpen());
        EXPECT_EQ(app.fileMenu().chooser().browser().model()->folder(), dir / "projects") << "Save As starts beside the project";
        ui.frames(app, 2);
        ui.type(app, "copy");
        ui.press(app, GLFW_KEY_ENTER);
        EXPECT_FALSE(app.fileMenu().chooser().isOpen());
        ASSERT_TRUE(fs::exists(dir / "projects" / "copy.momask")) << "the filter's extension is added";
        EXPECT_EQ(app.timeline().projectPath(), dir / "projects" / "copy.momask");
        EXPECT_EQ(timeline::loadProject(dir / "projects" / "copy.momask").timeline.clipCount(), 3);

        // An edit marks the title; Quit asks first (Escape: cancel) and the app stays.
        TimelineAction remove;
        remove.kind = TimelineAction::Kind::Remove;
        remove.clip = 2;
        app.handleTimelineAction(remove);
        ui.frames(app);
        EXPECT_EQ(app.fileMenu().windowTitle(), "copy.momask* - MoMask Studio");
        ui.press(app, GLFW_KEY_Q, true);
        EXPECT_FALSE(app.fileMenu().quitConfirmed()) << "unsaved changes: Quit asks first";
        ui.press(app, GLFW_KEY_ESCAPE);
        ui.frames(app, 2);
        EXPECT_FALSE(app.fileMenu().quitConfirmed());
        ui.press(app, GLFW_KEY_S, true);   // Ctrl+S saves the open project in place
        EXPECT_EQ(app.fileMenu().windowTitle(), "copy.momask - MoMask Studio");
        EXPECT_EQ(timeline::loadProject(dir / "projects" / "copy.momask").timeline.clipCount(), 2);

        ASSERT_GE(app.recentFiles().files().size(), 2u);
        EXPECT_EQ(app.recentFiles().files()[0], dir / "projects" / "copy.momask");
        EXPECT_EQ(app.recentFiles().files()[1], dir / "projects" / "three.momask");

        // Open Recent: the second entry, the original project.
        app.fileMenu().openRecent(1);
        ui.frames(app);
        EXPECT_EQ(app.timeline().projectPath(), dir / "projects" / "three.momask");
        EXPECT_EQ(app.timeline().timeline().clipCount(), 3);
        EXPECT_EQ(app.recentFiles().files()[0], dir / "projects" / "three.momask") << "reopened: first again";

        // A recent file that is gone is a notification naming it, and leaves the list.
        fs::remove(dir / "projects" / "copy.momask");
        app.fileMenu().openRecent(1);
        EXPECT_NE(app.notifications().recent().back().second.find("copy.momask"), std::string::npos);
        EXPECT_EQ(app.recentFiles().files().size(), 1u);

        ui.press(app, GLFW_KEY_Q, true);
        EXPECT_TRUE(app.fileMenu().quitConfirmed()) << "nothing unsaved: Quit quits";
        app.saveSettings();
    }
    const nlohmann::json saved = nlohmann::json::parse(readText(settings));
    ASSERT_EQ(saved.at("recent_files").size(), 1u);
    EXPECT_EQ(saved.at("recent_files")[0].get<std::string>(), (dir / "projects" / "three.momask").string());
    StudioApp again(StudioOptions{{}, 1, settings});
    ASSERT_EQ(again.recentFiles().files().size(), 1u) << "the recent list survives a restart";
}

}  // namespace
}  // namespace momask::ui
