#pragma once
// Autosave and crash recovery for .momask projects.
//
// Policy (the app drives it; the engine only provides the pieces):
//   * Where: a saved project DIR/NAME.momask autosaves to DIR/.NAME.momask.autosave (next to it, hidden,
//     so it moves with the project); an unsaved project autosaves to SETTINGS/untitled.momask.autosave
//     (SETTINGS: the app's settings folder, e.g. ~/.config/momask-studio).
//   * When: while the project has unsaved changes (UndoStack::modified()), every minute or so and
//     before risky work; each autosave is an atomic write (like saveProject), so a crash mid-autosave
//     leaves the previous autosave.
//   * After a successful save the app calls discardAutosave(): the project file is then the newest.
//   * On open (or at start-up for the untitled one): hasNewerAutosave() is true when the autosave exists
//     and is newer than the project file (or the project file is missing); the app then offers recover(),
//     which loads the autosave (the project stays "modified": the user saves it to keep it) or discards it.
#include <filesystem>
#include <optional>

#include "engine/timeline/Project.h"

namespace momask::timeline {

// projectFile: the project's path, or nullopt for an unsaved project (then settingsDir is used).
std::filesystem::path autosavePath(const std::optional<std::filesystem::path>& projectFile,
                                   const std::filesystem::path& settingsDir);
void saveAutosave(const Project& project, const std::filesystem::path& autosaveFile);
// True when autosaveFile exists and projectFile does not, or is older (modification times).
bool hasNewerAutosave(const std::filesystem::path& projectFile, const std::filesystem::path& autosaveFile);
// Convenience for a saved project: hasNewerAutosave(projectFile, autosavePath(projectFile, {})).
bool hasNewerAutosave(const std::filesystem::path& projectFile);
// Loads the autosave (errors name the autosave file and field, as loadProject).
Project recover(const std::filesystem::path& autosaveFile);
// Removes the autosave file if present (no error when absent).
void discardAutosave(const std::filesystem::path& autosaveFile);

}  // namespace momask::timeline
