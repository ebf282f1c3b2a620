#pragma once
// Every keyboard shortcut of the app in one table: StudioApp::handleShortcuts dispatches from it and
// the Help ▸ Keyboard shortcuts window lists it, so the two cannot drift. A chord is matched with
// its modifiers exactly (Ctrl+S is not Ctrl+Shift+S).
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

namespace momask::ui {

enum class ShortcutAction {
    Generate, PlayPause, NextFrame, PreviousFrame, FrameCharacter, Undo, Redo,
    NewProject, Open, Save, SaveAs, ExportTimeline, ExportClip, Quit   // the File menu's
};

// Where a shortcut works: Anywhere also while a text field has the keyboard (Ctrl+Enter in the
// prompt box); NotTyping only when no text field is being edited.
enum class ShortcutScope { Anywhere, NotTyping };

struct KeyChord {
    bool ctrl = false, shift = false;
    // ImGui 1.86 names only a few keys (arrows, Space, Enter, ...) and not most letters: `named` is
    // one of them, or ImGuiKey_COUNT for a letter, which the GLFW backend indexes by its ASCII capital.
    ImGuiKey named = ImGuiKey_COUNT;
    char letter = 0;

    int keyIndex() const;    // the io.KeysDown index of the key
    std::string text() const;   // "Ctrl+Shift+Z"
    bool operator==(const KeyChord& o) const;
};

struct Shortcut {
    ShortcutAction action;
    std::vector<KeyChord> chords;   // any of them does it
    const char* label;              // what it does, as the shortcuts window says
    ShortcutScope scope;
};

const std::vector<Shortcut>& shortcuts();
const char* scopeText(ShortcutScope scope);
// The first chord of `action` as the menus show it ("Ctrl+Shift+S"); empty when it has none.
std::string shortcutText(ShortcutAction action);
// The action `chord` does, or none; typing: a text field has the keyboard.
std::optional<ShortcutAction> shortcutFor(const KeyChord& chord, bool typing);
// The actions whose chord was pressed this ImGui frame (with exactly its modifiers, no Alt).
std::vector<ShortcutAction> pressedShortcuts();

}  // namespace momask::ui
