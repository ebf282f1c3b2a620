// The File menu driven as a user would, StudioApp in-process on a headless GL context: Ctrl+O, a
// path typed into the in-app browser and Enter; Ctrl+Shift+S and a new name, then onto an existing
// file (Replace); Open Recent; the files on disk, the window title, the recent list in the settings
// file, and Quit asking about unsaved changes.
#include "ui/StudioApp.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>   // the key codes only
#include <imgui.h>
#include <imgui_internal.h>
#include <nlohmann/json.hpp>

#include "HeadlessGl.h"
#include "ImGuiDriver.h"
#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/motion/Bvh.h"
#include "engine/timeline/ProjectFile.h"
#include "ui/FileMenu.h"

namespace momask::ui {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& file) {
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// StudioApp's frames driven by an ImGuiDriver, with text typed into the field that has the keyboard.
class Harness {
public:
    Harness(test::ImGuiDriver& input, StudioApp& app) : input_(input), app_(app) {}
    void frames(int n = 1) {
        for (int i = 0; i < n; ++i) input_.frame(ui());
    }
    void press(int key, bool ctrl = false, bool shift = false) { input_.press(key, ctrl, shift, ui()); }
    void type(const std::string& text) {
        ImGui::GetIO().AddInputCharactersUTF8(text.c_str());
        frames();
    }
    void click(ImVec2 at) { input_.click(at, ui()); }

private:
    std::function<void(double)> ui() {
        return [this](double now) { app_.frame(1.0f / 60.0f, now); };
    }
    test::ImGuiDriver& input_;
    StudioApp& app_;
};

// Where the in-app browser's "Replace" button is: the first button under the question's two lines.
ImVec2 replaceButton() {
    const ImGuiWindow* w = ImGui::FindWindowByName("Replace file?###file-browser-overwrite");
    if (!w) return ImVec2(-1, -1);
    const ImGuiStyle& style = ImGui::GetStyle();
    const float y = w->Pos.y + w->TitleBarHeight() + style.WindowPadding.y + 2.0f * ImGui::GetTextLineHeightWithSpacing() +
                    ImGui::GetFrameHeight() * 0.5f;
    return ImVec2(w->Pos.x + style.WindowPadding.x + style.FramePadding.x + 4.0f, y);
}

// Where the export options' "Choose file..." button is: under the title line and the options row.
ImVec2 chooseFileButton() {
    const ImGuiWindow* w = ImGui::FindWindowByName("Export###file-menu-export");
    if (!w) return ImVec2(-1, -1);
    const ImGuiStyle& style = ImGui::GetStyle();
    const float y = w->Pos.y + w->TitleBarHeight() + style.WindowPadding.y + ImGui::GetTextLineHeightWithSpacing() +
                    ImGui::GetFrameHeightWithSpacing() + ImGui::GetFrameHeight() * 0.5f;
    return ImVec2(w->Pos.x + style.WindowPadding.x + style.FramePadding.x + 4.0f, y);
}

timeline::Project threeClips() {
    const auto c = test::bandaiLikeCharacter();
    timeline::Project project;
    for (const auto& m : {test::walkingMotion(c, 60, 30.0f), test::wavingMotion(c, 45, 30.0f), test::walkingMotion(c, 30, 30.0f)})
        project.timeline.add(timeline::Clip::fromMotion(std::make_shared<const motion::Motion>(m), "clip"));
    return project;
}

TEST(FileMenu, OpenSaveAsAndOpenRecentThroughTheInAppBrowser) {
    test::HeadlessGl gl;
    if (!gl.ok()) GTEST_SKIP() << gl.error();
    ::setenv("MOMASK_FILE_DIALOG", "inapp", 1);
    const fs::path dir = fs::weakly_canonical(test::scratchDir());
    fs::create_directories(dir / "projects");
    timeline::saveProject(threeClips(), dir / "projects" / "three.momask");
    const fs::path settings = dir / "config" / "settings.json";

    {
        test::ImGuiDriver input;   // the ImGui context, made before the app and destroyed after it
        StudioApp app(StudioOptions{{}, 1, settings});
        Harness ui(input, app);
        ui.frames(2);
        EXPECT_EQ(app.fileMenu().windowTitle(), "Untitled - MoMask Studio");

        // Open...: Ctrl+O, the path typed into the browser's field, Enter.
        ui.press(GLFW_KEY_O, true);
        ASSERT_TRUE(app.fileMenu().chooser().browser().isOpen()) << "Ctrl+O opens the in-app browser";
        ui.frames(2);
        ui.type((dir / "projects").string());
        ui.press(GLFW_KEY_ENTER);   // a folder: the browser goes there
        ASSERT_TRUE(app.fileMenu().chooser().browser().isOpen());
        EXPECT_EQ(app.fileMenu().chooser().browser().model()->folder(), dir / "projects");
        ASSERT_EQ(app.fileMenu().chooser().browser().model()->entries().size(), 1u);
        ui.frames(2);   // the field takes the keyboard again
        ui.type("three.momask");
        ui.press(GLFW_KEY_ENTER);
        ASSERT_FALSE(app.fileMenu().chooser().isOpen()) << app.fileMenu().chooser().browser().model()->error();
        ASSERT_EQ(app.timeline().projectPath(), dir / "projects" / "three.momask");
        EXPECT_EQ(app.timeline().timeline().clipCount(), 3);
        EXPECT_EQ(app.fileMenu().windowTitle(), "three.momask - MoMask Studio");

        // Save As...: Ctrl+Shift+S; the suggested name is selected, so typing replaces it.
        ui.press(GLFW_KEY_S, true, true);
        ASSERT_TRUE(app.fileMenu().chooser().browser().isOpen());
        EXPECT_EQ(app.fileMenu().chooser().browser().model()->folder(), dir / "projects") << "Save As starts beside the project";
        ui.frames(2);
        ui.type("copy");
        ui.press(GLFW_KEY_ENTER);
        EXPECT_FALSE(app.fileMenu().chooser().isOpen());
        ASSERT_TRUE(fs::exists(dir / "projects" / "copy.momask")) << "the filter's extension is added";
        EXPECT_EQ(app.timeline().projectPath(), dir / "projects" / "copy.momask");
        EXPECT_EQ(timeline::loadProject(dir / "projects" / "copy.momask").timeline.clipCount(), 3);

        // Save As onto an existing file asks first; Replace writes it.
        ui.press(GLFW_KEY_S, true, true);
        ui.frames(2);
        const size_t notes = app.notifications().recent().size();
        ui.press(GLFW_KEY_ENTER);   // the suggested name, copy.momask, exists
        ASSERT_TRUE(app.fileMenu().chooser().isOpen());
        ASSERT_TRUE(app.fileMenu().chooser().browser().model()->overwritePending());
        EXPECT_EQ(app.notifications().recent().size(), notes) << "nothing is saved before the user says Replace";
        ui.frames(2);
        ui.click(replaceButton());
        EXPECT_FALSE(app.fileMenu().chooser().isOpen()) << "Replace closes the browser";
        ASSERT_GT(app.notifications().recent().size(), notes);
        EXPECT_EQ(app.notifications().recent().back().second, "Saved " + (dir / "projects" / "copy.momask").string());

        // An edit marks the title; Quit asks first (Escape: cancel) and the app stays.
        TimelineAction remove;
        remove.kind = TimelineAction::Kind::Remove;
        remove.clip = 2;
        app.handleTimelineAction(remove);
        ui.frames();
        EXPECT_EQ(app.fileMenu().windowTitle(), "copy.momask* - MoMask Studio");
        ui.press(GLFW_KEY_Q, true);
        EXPECT_FALSE(app.fileMenu().quitConfirmed()) << "unsaved changes: Quit asks first";
        ui.press(GLFW_KEY_ESCAPE);
        ui.frames(2);
        EXPECT_FALSE(app.fileMenu().quitConfirmed());
        ui.press(GLFW_KEY_S, true);   // Ctrl+S saves the open project in place
        EXPECT_EQ(app.fileMenu().windowTitle(), "copy.momask - MoMask Studio");
        EXPECT_EQ(timeline::loadProject(dir / "projects" / "copy.momask").timeline.clipCount(), 2);

        ASSERT_GE(app.recentFiles().files().size(), 2u);
        EXPECT_EQ(app.recentFiles().files()[0], dir / "projects" / "copy.momask");
        EXPECT_EQ(app.recentFiles().files()[1], dir / "projects" / "three.momask");

        // Open Recent: the second entry, the original project.
        app.fileMenu().openRecent(1);
        ui.frames();
        EXPECT_EQ(app.timeline().projectPath(), dir / "projects" / "three.momask");
        EXPECT_EQ(app.timeline().timeline().clipCount(), 3);
        EXPECT_EQ(app.recentFiles().files()[0], dir / "projects" / "three.momask") << "reopened: first again";

        // A recent file that is gone is a notification naming it, and leaves the list.
        fs::remove(dir / "projects" / "copy.momask");
        app.fileMenu().openRecent(1);
        EXPECT_NE(app.notifications().recent().back().second.find("copy.momask"), std::string::npos);
        EXPECT_EQ(app.recentFiles().files().size(), 1u);

        ui.press(GLFW_KEY_Q, true);
        EXPECT_TRUE(app.fileMenu().quitConfirmed()) << "nothing unsaved: Quit quits";
        app.saveSettings();
    }
    const nlohmann::json saved = nlohmann::json::parse(readText(settings));
    ASSERT_EQ(saved.at("recent_files").size(), 1u);
    EXPECT_EQ(saved.at("recent_files")[0].get<std::string>(), (dir / "projects" / "three.momask").string());
    test::ImGuiDriver input;
    StudioApp again(StudioOptions{{}, 1, settings});
    ASSERT_EQ(again.recentFiles().files().size(), 1u) << "the recent list survives a restart";
}

// Export clip... (Ctrl+Shift+E) and Export timeline... (Ctrl+E): the options, "Choose file...", a
// name typed into the in-app browser; the files written are a BVH and a glb.
TEST(FileMenu, ExportsTheClipAndTheTimelineThroughTheInAppBrowser) {
    test::HeadlessGl gl;
    if (!gl.ok()) GTEST_SKIP() << gl.error();
    ::setenv("MOMASK_FILE_DIALOG", "inapp", 1);
    const fs::path dir = fs::weakly_canonical(test::scratchDir());
    motion::writeBvh(test::walkingMotion(test::bandaiLikeCharacter(), 90, 30.0f), dir / "walk.bvh");
    test::ImGuiDriver input;
    StudioApp app(StudioOptions{{}, 1, {}});
    Harness ui(input, app);
    ASSERT_TRUE(app.openBvh((dir / "walk.bvh").string()));
    ui.frames(2);
    EXPECT_FALSE(app.canExportTimeline()) << "nothing on the timeline yet";

    ui.press(GLFW_KEY_E, true, true);
    ui.frames(2);
    ui.click(chooseFileButton());
    ASSERT_TRUE(app.fileMenu().chooser().browser().isOpen()) << "Choose file... opens the browser";
    EXPECT_EQ(app.fileMenu().chooser().browser().model()->folder(), dir) << "beside the last file opened";
    ui.frames(2);
    ui.type("walk-out.bvh");
    ui.press(GLFW_KEY_ENTER);
    ASSERT_TRUE(fs::exists(dir / "walk-out.bvh")) << app.notifications().recent().back().second;
    EXPECT_EQ(motion::readBvh(dir / "walk-out.bvh").frameCount(), 90);

    TimelineAction add;
    add.kind = TimelineAction::Kind::AddCurrent;
    app.handleTimelineAction(add);
    ASSERT_TRUE(app.canExportTimeline());
    ui.press(GLFW_KEY_E, true);
    ui.frames(2);
    ui.click(chooseFileButton());
    ASSERT_TRUE(app.fileMenu().chooser().browser().isOpen());
    ui.frames(2);
    ui.type("timeline");
    ui.press(GLFW_KEY_ENTER);
    ASSERT_TRUE(fs::exists(dir / "timeline.glb")) << "the glb filter's extension is added";
    EXPECT_EQ(readText(dir / "timeline.glb").substr(0, 4), "glTF");
}

}  // namespace
}  // namespace momask::ui
