#include "engine/timeline/Autosave.h"

#include "engine/timeline/ProjectFile.h"

namespace momask::timeline {

std::filesystem::path autosavePath(const std::optional<std::filesystem::path>& projectFile, const std::filesystem::path& settingsDir) {
    if (!projectFile) return settingsDir / "untitled.momask.autosave";
    return projectFile->parent_path() / ("." + projectFile->filename().string() + ".autosave");
}

void saveAutosave(const Project& project, const std::filesystem::path& autosaveFile) { saveProject(project, autosaveFile); }

bool hasNewerAutosave(const std::filesystem::path& projectFile, const std::filesystem::path& autosaveFile) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(autosaveFile, ec)) return false;
    if (!std::filesystem::exists(projectFile, ec)) return true;
    const auto saved = std::filesystem::last_write_time(projectFile, ec);
    if (ec) return true;
    const auto autosaved = std::filesystem::last_write_time(autosaveFile, ec);
    return !ec && autosaved > saved;
}

bool hasNewerAutosave(const std::filesystem::path& projectFile) {
    return hasNewerAutosave(projectFile, autosavePath(projectFile, {}));
}

Project recover(const std::filesystem::path& autosaveFile) { return loadProject(autosaveFile); }

void discardAutosave(const std::filesystem::path& autosaveFile) {
    std::error_code ec;
    std::filesystem::remove(autosaveFile, ec);
}

}  // namespace momask::timeline
