#pragma once
// The File menu and what its items do: New, Open..., Open Recent, Save, Save As..., Import BVH...,
// Import character..., Export clip... / Export timeline... (with the export options) and Quit. File
// names come from a FileChooser (native when there is one). New, opening a project and Quit first
// ask about unsaved timeline changes (Save / Discard / Cancel); Save without a project file is
// Save As. Every file opened or saved goes to the recent list (StudioSettings). The window title
// names the project and marks unsaved changes.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ui/FileChooser.h"

namespace momask::ui {

class StudioApp;

class FileMenu {
public:
    enum class Command { New, Open, Save, SaveAs, ImportBvh, ImportCharacter, ExportClip, ExportTimeline, Quit };

    FileMenu(StudioApp& app, std::vector<FileChooserKind> order);

    // The menu inside the main menu bar (call between BeginMainMenuBar and EndMainMenuBar).
    void drawMenu();
    // Every frame: the open file dialog, the unsaved-changes question and the export options.
    void draw();
    // What a menu item, its shortcut or the window's close button (Quit) does. Refused (with a
    // notification) while one of its dialogs is open, as a modal dialog would be.
    void run(Command command);
    // Opens `file` by its kind: .bvh a motion, .glb/.gltf a character, anything else a project
    // (asking about unsaved changes first). What Open Recent's items and an Open... answer do.
    void open(const std::filesystem::path& file);
    void openRecent(size_t index);

    // "walk.momask* - MoMask Studio": the project's file name ("Untitled" before it has one) and
    // "*" while the timeline has unsaved changes.
    std::string windowTitle() const;
    // True once Quit was answered (no unsaved changes, or Save / Discard): the app may close.
    bool quitConfirmed() const { return quit_; }
    FileChooser& chooser() { return chooser_; }

private:
    // What waits for the unsaved-changes answer (or for a Save As started by that answer).
    enum class Guarded { None, New, OpenFile, Quit };
    // What the file dialog's answer is for.
    enum class Purpose { Open, SaveAs, ImportBvh, ImportCharacter, ExportClip, ExportTimeline };

    void guard(Guarded action, std::filesystem::path file = {});
    void proceed(Guarded action, const std::filesystem::path& file);
    void choose(Purpose purpose, FileDialogRequest request);
    void answered(Purpose purpose, const std::filesystem::path& file);
    bool save();   // false when it started a Save As (or failed)
    void drawUnsavedQuestion();
    void drawExportOptions();
    std::filesystem::path startFolder() const;

    StudioApp& app_;
    FileChooser chooser_;
    Purpose purpose_ = Purpose::Open;
    Guarded asking_ = Guarded::None;       // the unsaved-changes question is open for this
    Guarded afterSave_ = Guarded::None;    // continues once the Save As it started has saved
    std::filesystem::path guardedFile_;
    std::optional<Purpose> exporting_;     // the export options window is open for this
    bool quit_ = false;
};

}  // namespace momask::ui
