#pragma once
// A named set of file extensions a file dialog offers ("BVH motion (*.bvh)").
#include <string>
#include <vector>

namespace momask::ui {

struct FileFilter {
    std::string name;                      // shown to the user, e.g. "BVH motion"
    std::vector<std::string> extensions;   // lower case with the dot (".bvh"); empty: every file

    // Whether a file named `fileName` passes (the extension compared case-insensitively).
    bool matches(const std::string& fileName) const;
    // "BVH motion (*.bvh)" (or "All files (*)" for an empty extension list).
    std::string label() const;
};

}  // namespace momask::ui
