#include "ui/Shortcuts.h"

namespace momask::ui {
namespace {

KeyChord key(ImGuiKey named) { return KeyChord{false, false, named, 0}; }
KeyChord letter(char c) { return KeyChord{false, false, ImGuiKey_COUNT, c}; }
KeyChord ctrl(KeyChord k) {
    k.ctrl = true;
    return k;
}
KeyChord ctrlShift(KeyChord k) {
    k.ctrl = k.shift = true;
    return k;
}

const char* keyName(ImGuiKey named) {
    switch (named) {
        case ImGuiKey_Space: return "Space";
        case ImGuiKey_Enter: return "Enter";
        case ImGuiKey_LeftArrow: return "Left";
        case ImGuiKey_RightArrow: return "Right";
        default: return "?";
    }
}

}  // namespace

int KeyChord::keyIndex() const { return named == ImGuiKey_COUNT ? letter : ImGui::GetKeyIndex(named); }

std::string KeyChord::text() const {
    std::string s = ctrl ? "Ctrl+" : "";
    if (shift) s += "Shift+";
    return named == ImGuiKey_COUNT ? s + letter : s + keyName(named);
}

bool KeyChord::operator==(const KeyChord& o) const {
    return ctrl == o.ctrl && shift == o.shift && named == o.named && letter == o.letter;
}

const std::vector<Shortcut>& shortcuts() {
    static const std::vector<Shortcut> table = {
        {ShortcutAction::Generate, {ctrl(key(ImGuiKey_Enter))}, "Generate the prompt", ShortcutScope::Anywhere},
        {ShortcutAction::PlayPause, {key(ImGuiKey_Space)}, "Play / pause", ShortcutScope::NotTyping},
        {ShortcutAction::NextFrame, {key(ImGuiKey_RightArrow)}, "Next frame", ShortcutScope::NotTyping},
        {ShortcutAction::PreviousFrame, {key(ImGuiKey_LeftArrow)}, "Previous frame", ShortcutScope::NotTyping},
        {ShortcutAction::FrameCharacter, {letter('F')}, "Frame the character in the viewport", ShortcutScope::NotTyping},
        {ShortcutAction::Undo, {ctrl(letter('Z'))}, "Undo a timeline edit", ShortcutScope::NotTyping},
        {ShortcutAction::Redo, {ctrlShift(letter('Z')), ctrl(letter('Y'))}, "Redo a timeline edit", ShortcutScope::NotTyping},
        {ShortcutAction::NewProject, {ctrl(letter('N'))}, "New project (asks about unsaved changes)", ShortcutScope::Anywhere},
        {ShortcutAction::Open, {ctrl(letter('O'))}, "Open a project, BVH or character", ShortcutScope::Anywhere},
        {ShortcutAction::Save, {ctrl(letter('S'))}, "Save the project (Save As when it has no file yet)", ShortcutScope::Anywhere},
        {ShortcutAction::SaveAs, {ctrlShift(letter('S'))}, "Save the project under a new name", ShortcutScope::Anywhere},
        {ShortcutAction::ExportTimeline, {ctrl(letter('E'))}, "Export the timeline (.glb or .bvh)", ShortcutScope::Anywhere},
        {ShortcutAction::ExportClip, {ctrlShift(letter('E'))}, "Export the shown clip (.glb or .bvh)", ShortcutScope::Anywhere},
        {ShortcutAction::Quit, {ctrl(letter('Q'))}, "Quit (asks about unsaved changes)", ShortcutScope::Anywhere},
    };
    return table;
}

std::string shortcutText(ShortcutAction action) {
    for (const Shortcut& s : shortcuts())
        if (s.action == action && !s.chords.empty()) return s.chords.front().text();
    return {};
}

const char* scopeText(ShortcutScope scope) {
    return scope == ShortcutScope::Anywhere ? "anywhere, also while typing" : "when no text field is being edited";
}

std::optional<ShortcutAction> shortcutFor(const KeyChord& chord, bool typing) {
    for (const Shortcut& s : shortcuts()) {
        if (typing && s.scope != ShortcutScope::Anywhere) continue;
        for (const KeyChord& c : s.chords)
            if (c == chord) return s.action;
    }
    return std::nullopt;
}

std::vector<ShortcutAction> pressedShortcuts() {
    const ImGuiIO& io = ImGui::GetIO();
    std::vector<ShortcutAction> pressed;
    if (io.KeyAlt) return pressed;
    for (const Shortcut& s : shortcuts())
        for (const KeyChord& c : s.chords)
            if (ImGui::IsKeyPressed(c.keyIndex()) && shortcutFor(KeyChord{io.KeyCtrl, io.KeyShift, c.named, c.letter}, io.WantTextInput) == s.action)
                pressed.push_back(s.action);
    return pressed;
}

}  // namespace momask::ui
