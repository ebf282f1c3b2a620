// The one shortcut table (ui/Shortcuts.h) that the key handling dispatches from and the shortcuts
// window lists: every listed chord does its action when pressed (in the matcher, and in StudioApp
// itself), nothing unlisted does anything, and no chord is listed twice.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>

#include "HeadlessGl.h"
#include "ImGuiDriver.h"
#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/motion/Bvh.h"
#include "model/GeneratorTestModel.h"
#include "ui/Shortcuts.h"
#include "ui/ShortcutsWindow.h"
#include "ui/FileMenu.h"
#include "ui/StudioApp.h"

namespace {

using momask::ui::KeyChord;
using momask::ui::ShortcutAction;

// The actions dispatched while `key` goes down with these modifiers and up again.
std::vector<ShortcutAction> press(momask::test::ImGuiDriver& input, int key, bool ctrl, bool shift) {
    std::vector<ShortcutAction> pressed;
    input.press(key, ctrl, shift, [&](double) {
        for (const ShortcutAction a : momask::ui::pressedShortcuts()) pressed.push_back(a);
    });
    return pressed;
}

}  // namespace

TEST(Shortcuts, EveryListedChordDispatchesItsAction) {
    momask::test::ImGuiDriver input;
    for (const momask::ui::Shortcut& s : momask::ui::shortcuts()) {
        ASSERT_FALSE(s.chords.empty()) << s.label;
        for (const KeyChord& c : s.chords) {
            const std::vector<ShortcutAction> pressed = press(input, c.keyIndex(), c.ctrl, c.shift);
            ASSERT_EQ(pressed.size(), 1u) << c.text();
            EXPECT_EQ(pressed[0], s.action) << c.text();
        }
    }
}

TEST(Shortcuts, NothingOutsideTheTableDispatches) {
    momask::test::ImGuiDriver input;
    for (int key = 0; key < 512; ++key)
        for (int mods = 0; mods < 4; ++mods) {
            const bool ctrl = mods & 1, shift = mods & 2;
            if (press(input, key, ctrl, shift).empty()) continue;
            // What was dispatched must be a listed chord: find the one this key and these modifiers form.
            bool found = false;
            for (const momask::ui::Shortcut& s : momask::ui::shortcuts())
                for (const KeyChord& c : s.chords) found |= c.keyIndex() == key && c.ctrl == ctrl && c.shift == shift;
            EXPECT_TRUE(found) << "key " << key << " ctrl " << ctrl << " shift " << shift << " dispatches but is not listed";
        }
}

TEST(Shortcuts, NoChordIsListedTwiceAndTypingOnlyLetsAnywhereShortcutsThrough) {
    std::set<std::string> seen;
    for (const momask::ui::Shortcut& s : momask::ui::shortcuts())
        for (const KeyChord& c : s.chords) {
            EXPECT_TRUE(seen.insert(c.text()).second) << c.text() << " is listed twice";
            EXPECT_EQ(momask::ui::shortcutFor(c, false), s.action) << c.text();
            EXPECT_EQ(momask::ui::shortcutFor(c, true).has_value(), s.scope == momask::ui::ShortcutScope::Anywhere) << c.text();
        }
    EXPECT_EQ(momask::ui::shortcutFor(KeyChord{true, false, ImGuiKey_Enter, 0}, true), ShortcutAction::Generate)
        << "Ctrl+Enter generates from inside the prompt box";
}

// The shortcuts window's rows are the table's entries, one per action, with all of its chords.
TEST(Shortcuts, TheShortcutsWindowListsTheTable) {
    const std::vector<momask::ui::ShortcutRow> rows = momask::ui::shortcutRows();
    const std::vector<momask::ui::Shortcut>& table = momask::ui::shortcuts();
    ASSERT_EQ(rows.size(), table.size());
    for (size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(rows[i].action, table[i].label);
        for (const KeyChord& c : table[i].chords) EXPECT_NE(rows[i].keys.find(c.text()), std::string::npos) << rows[i].keys;
        EXPECT_EQ(rows[i].where, momask::ui::scopeText(table[i].scope));
    }
}

namespace {

int differingBytes(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    if (a.size() != b.size()) return static_cast<int>(std::max(a.size(), b.size()));
    int n = 0;
    for (size_t i = 0; i < a.size(); ++i) n += std::abs(a[i] - b[i]) > 24;
    return n;
}

}  // namespace

// Each chord of the table, pressed in a running StudioApp (in-process, headless GL, the tiny random
// model), does what its row says; a row without a check here fails.
TEST(Shortcuts, TheAppDoesWhatEachShortcutSays) {
    momask::test::HeadlessGl gl;
    if (!gl.ok()) GTEST_SKIP() << gl.error();
    namespace fs = std::filesystem;
    const fs::path dir = momask::test::scratchDir();
    const fs::path model = momask::test::writeTinyModel(dir / "model");
    momask::motion::writeBvh(momask::test::walkingMotion(momask::test::bandaiLikeCharacter(), 90, 30.0f), dir / "walk.bvh");
    ::setenv("MOMASK_FILE_DIALOG", "inapp", 1);   // File > Open and Save As open the in-app browser
    momask::test::ImGuiDriver input;
    momask::ui::StudioApp app(momask::ui::StudioOptions{model, 1, {}});
    const auto ui = [&](double now) { app.frame(1.0f / 60.0f, now); };
    ASSERT_TRUE(app.openBvh((dir / "walk.bvh").string()));
    input.frame(ui);
    std::set<ShortcutAction> done;
    momask::ui::TimelineAction add;
    add.kind = momask::ui::TimelineAction::Kind::AddCurrent;
    for (const momask::ui::Shortcut& s : momask::ui::shortcuts())
        for (const KeyChord& c : s.chords) {
            SCOPED_TRACE(c.text());
            momask::ui::Playback& playback = app.playback();
            const auto pressChord = [&] { input.press(c.keyIndex(), c.ctrl, c.shift, ui); };
            switch (s.action) {
                case ShortcutAction::PlayPause: {
                    const bool playing = playback.playing();
                    pressChord();
                    EXPECT_NE(playback.playing(), playing);
                    done.insert(s.action);
                    break;
                }
                case ShortcutAction::NextFrame:
                case ShortcutAction::PreviousFrame: {
                    playback.setPlaying(false);
                    playback.seek(40.0f / playback.fps());
                    pressChord();
                    EXPECT_EQ(playback.frame(), s.action == ShortcutAction::NextFrame ? 41 : 39);
                    done.insert(s.action);
                    break;
                }
                case ShortcutAction::FrameCharacter: {   // zoomed out by the wheel, F frames the character again
                    playback.setPlaying(false);
                    pressChord();
                    const std::vector<uint8_t> framed = app.viewport().target().readPixels();
                    ImGui::GetIO().MousePos = ImVec2(640, 250);   // over the viewport
                    for (int i = 0; i < 6; ++i) {
                        ImGui::GetIO().MouseWheel = -1.0f;
                        input.frame(ui);
                    }
                    ImGui::GetIO().MousePos = ImVec2(-1, -1);
                    input.frame(ui);
                    ASSERT_GT(differingBytes(framed, app.viewport().target().readPixels()), 1000) << "the wheel did not zoom";
                    pressChord();
                    EXPECT_LT(differingBytes(framed, app.viewport().target().readPixels()), 100);
                    done.insert(s.action);
                    break;
                }
                case ShortcutAction::Undo:
                case ShortcutAction::Redo: {
                    app.handleTimelineAction(add);
                    const int clips = app.timeline().timeline().clipCount();
                    if (s.action == ShortcutAction::Redo) input.press('Z', true, false, ui);   // something to redo
                    pressChord();
                    EXPECT_EQ(app.timeline().timeline().clipCount(), s.action == ShortcutAction::Undo ? clips - 1 : clips);
                    done.insert(s.action);
                    break;
                }
                case ShortcutAction::Save: {
                    ASSERT_TRUE(app.saveProject(dir / "project.momask"));
                    app.handleTimelineAction(add);
                    ASSERT_TRUE(app.timeline().modified());
                    pressChord();
                    EXPECT_FALSE(app.timeline().modified()) << "not saved";
                    done.insert(s.action);
                    break;
                }
                case ShortcutAction::NewProject: {   // nothing unsaved: the timeline empties at once
                    app.handleTimelineAction(add);
                    ASSERT_TRUE(app.saveProject(dir / "project.momask"));
                    pressChord();
                    EXPECT_EQ(app.timeline().timeline().clipCount(), 0);
                    done.insert(s.action);
                    break;
                }
                case ShortcutAction::Open:
                case ShortcutAction::SaveAs: {   // the file dialog (the in-app browser here) opens; Escape closes it
                    pressChord();
                    EXPECT_TRUE(app.fileMenu().chooser().browser().isOpen());
                    input.press(256, false, false, ui);   // GLFW_KEY_ESCAPE
                    EXPECT_FALSE(app.fileMenu().chooser().isOpen());
                    done.insert(s.action);
                    break;
                }
                case ShortcutAction::ExportTimeline:
                case ShortcutAction::ExportClip: {   // the export options open (a modal popup); Escape closes them
                    app.handleTimelineAction(add);
                    pressChord();
                    EXPECT_TRUE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
                    input.press(256, false, false, ui);
                    EXPECT_FALSE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
                    done.insert(s.action);
                    break;
                }
                case ShortcutAction::Quit: {   // nothing unsaved: Quit needs no answer
                    ASSERT_TRUE(app.saveProject(dir / "project.momask"));
                    pressChord();
                    EXPECT_TRUE(app.fileMenu().quitConfirmed());
                    done.insert(s.action);
                    break;
                }
                case ShortcutAction::Generate: {
                    app.promptSettings().seconds = 1.0f;
                    pressChord();
                    EXPECT_NE(app.generationState(), momask::generate::JobState::Idle) << "no generation started";
                    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
                    while (app.generation().busy() && std::chrono::steady_clock::now() < deadline) input.frame(ui);
                    input.frame(ui);   // the frame that takes the result
                    ASSERT_EQ(app.generationState(), momask::generate::JobState::Finished) << app.generation().error();
                    ASSERT_TRUE(app.openBvh((dir / "walk.bvh").string()));   // the walk again, for the next rows
                    done.insert(s.action);
                    break;
                }
            }
        }
    for (const momask::ui::Shortcut& s : momask::ui::shortcuts()) EXPECT_EQ(done.count(s.action), 1u) << "not checked: " << s.label;
}
