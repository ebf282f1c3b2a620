#pragma once
// What the app asks a file dialog for: open an existing file or choose where to save one, with the
// filters offered and where it starts. Every chooser (portal, zenity/kdialog, the in-app browser)
// takes the same request.
#include <filesystem>
#include <string>
#include <vector>

#include "ui/FileFilter.h"

namespace momask::ui {

enum class FileDialogMode { Open, Save };

struct FileDialogRequest {
    FileDialogMode mode = FileDialogMode::Open;
    std::string title;                  // the dialog's title, e.g. "Open project"
    std::vector<FileFilter> filters;    // the first is selected at start; empty: every file
    std::filesystem::path folder;       // the folder it starts in; empty: the working directory
    std::string fileName;               // Save: the suggested file name (no folder)
};

}  // namespace momask::ui
