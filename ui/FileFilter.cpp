#include "ui/FileFilter.h"

#include <algorithm>
#include <cctype>

namespace momask::ui {

bool FileFilter::matches(const std::string& fileName) const {
    if (extensions.empty()) return true;
    std::string lower = fileName;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return std::any_of(extensions.begin(), extensions.end(), [&](const std::string& ext) {
        return lower.size() > ext.size() && lower.compare(lower.size() - ext.size(), ext.size(), ext) == 0;
    });
}

std::string FileFilter::label() const {
    std::string patterns;
    for (const std::string& ext : extensions) patterns += (patterns.empty() ? "*" : " *") + ext;
    return name + " (" + (patterns.empty() ? "*" : patterns) + ")";
}

}  // namespace momask::ui
