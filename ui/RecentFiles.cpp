#include "ui/RecentFiles.h"

#include <algorithm>
#include <system_error>

namespace momask::ui {
namespace {

std::filesystem::path normalised(const std::filesystem::path& file) {
    std::error_code error;
    const std::filesystem::path absolute = std::filesystem::absolute(file, error);
    return (error ? file : absolute).lexically_normal();
}

}  // namespace

void RecentFiles::add(const std::filesystem::path& file) {
    if (file.empty()) return;
    const std::filesystem::path f = normalised(file);
    files_.erase(std::remove(files_.begin(), files_.end(), f), files_.end());
    files_.insert(files_.begin(), f);
    if (files_.size() > kMax) files_.resize(kMax);
}

void RecentFiles::remove(const std::filesystem::path& file) {
    const std::filesystem::path f = normalised(file);
    files_.erase(std::remove(files_.begin(), files_.end(), f), files_.end());
}

}  // namespace momask::ui
