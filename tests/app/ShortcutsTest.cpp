// The one shortcut table (ui/Shortcuts.h) that the key handling dispatches from and the shortcuts
// window lists: every listed chord does its action when pressed, nothing unlisted does anything, and
// no chord is listed twice. No GL: ImGui's input runs without a renderer.
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>

#include "ui/Shortcuts.h"
#include "ui/ShortcutsWindow.h"

namespace {

using momask::ui::KeyChord;
using momask::ui::ShortcutAction;

// An ImGui context with the GLFW backend's key map (GLFW key codes: ASCII for letters and Space).
class ImGuiInput {
public:
    ImGuiInput() {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(800, 600);
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
        io.KeyMap[ImGuiKey_Space] = 32;
        io.KeyMap[ImGuiKey_Enter] = 257;
        io.KeyMap[ImGuiKey_RightArrow] = 262;
        io.KeyMap[ImGuiKey_LeftArrow] = 263;
    }
    ~ImGuiInput() { ImGui::DestroyContext(); }

    // The actions dispatched on the frame where `key` goes down with these modifiers.
    std::vector<ShortcutAction> press(int key, bool ctrl, bool shift) {
        ImGuiIO& io = ImGui::GetIO();
        frame();
        io.KeysDown[key] = true;
        io.KeyCtrl = ctrl;
        io.KeyShift = shift;
        ImGui::NewFrame();
        std::vector<ShortcutAction> pressed = momask::ui::pressedShortcuts();
        ImGui::Render();
        io.KeysDown[key] = false;
        io.KeyCtrl = io.KeyShift = false;
        frame();
        return pressed;
    }

private:
    static void frame() {
        ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
        ImGui::NewFrame();
        ImGui::Render();
    }
};

}  // namespace

TEST(Shortcuts, EveryListedChordDispatchesItsAction) {
    ImGuiInput input;
    for (const momask::ui::Shortcut& s : momask::ui::shortcuts()) {
        ASSERT_FALSE(s.chords.empty()) << s.label;
        for (const KeyChord& c : s.chords) {
            const std::vector<ShortcutAction> pressed = input.press(c.keyIndex(), c.ctrl, c.shift);
            ASSERT_EQ(pressed.size(), 1u) << c.text();
            EXPECT_EQ(pressed[0], s.action) << c.text();
        }
    }
}

TEST(Shortcuts, NothingOutsideTheTableDispatches) {
    ImGuiInput input;
    for (int key = 0; key < 512; ++key)
        for (int mods = 0; mods < 4; ++mods) {
            const bool ctrl = mods & 1, shift = mods & 2;
            if (input.press(key, ctrl, shift).empty()) continue;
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
