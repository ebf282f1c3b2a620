#pragma once
// The File menu's Open Recent list: the last files opened or saved, most recent first, each once
// (paths compared after making them absolute and normal), at most kMax. Kept in StudioSettings.
#include <filesystem>
#include <vector>

namespace momask::ui {

class RecentFiles {
public:
    static constexpr size_t kMax = 10;

    // Puts `file` first (moving it up when already listed) and drops the oldest beyond kMax.
    void add(const std::filesystem::path& file);
    void remove(const std::filesystem::path& file);
    void clear() { files_.clear(); }
    const std::vector<std::filesystem::path>& files() const { return files_; }

private:
    std::vector<std::filesystem::path> files_;
};

}  // namespace momask::ui
