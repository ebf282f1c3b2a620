#pragma once
// The in-app file browser: a modal ImGui window over a FileBrowserModel, with places (home, the
// working folder, recent folders) on the left, the folder's entries, a path / file name field
// (focused when it opens: type a path and press Enter), the filter and Open/Save and Cancel. In
// Save mode an existing file is replaced only after "Replace" in a second modal. The last of the
// file choosers (FileChooser), and the one tests drive.
#include <optional>

#include "ui/FileBrowserModel.h"
#include "ui/FileDialogAnswer.h"

namespace momask::ui {

class FileBrowser {
public:
    void open(FileDialogRequest request, std::vector<FileBrowserModel::Place> places);
    bool isOpen() const { return model_.has_value(); }
    // Draws it while open (call every frame). Chosen or Cancelled once, on the frame it closes.
    std::optional<FileDialogAnswer> draw();
    FileBrowserModel* model() { return model_ ? &*model_ : nullptr; }

private:
    void drawPlaces();
    void drawEntries();
    bool drawOverwriteQuestion();   // true when the user confirmed
    void setField(const std::string& text);

    std::optional<FileBrowserModel> model_;
    bool focusField_ = false;   // give the path field the keyboard in the next frame
    char field_[1024] = {};
};

}  // namespace momask::ui
