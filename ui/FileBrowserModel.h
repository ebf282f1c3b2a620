#pragma once
// The in-app file browser without its drawing (FileBrowser draws it with ImGui): the folder shown,
// its entries under the selected filter, navigation, the typed path and, in Save mode, the check
// before overwriting. Needs no GL or ImGui context, so tests drive it directly.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ui/FileDialogRequest.h"

namespace momask::ui {

class FileBrowserModel {
public:
    struct Entry {
        std::string name;              // file name in folder()
        bool folder = false;
        std::uintmax_t bytes = 0;      // files only
    };
    struct Place {
        std::string label;             // "Home", "Working folder" or the folder's name
        std::filesystem::path folder;
    };

    // Starts in request.folder (the working directory when empty or not a folder).
    explicit FileBrowserModel(FileDialogRequest request, std::vector<Place> places = {});

    // Home, the working directory, then the folders of `recentFiles` (most recent first), each
    // once and only when it is a folder that exists.
    static std::vector<Place> placesFor(const std::vector<std::filesystem::path>& recentFiles);

    const FileDialogRequest& request() const { return request_; }
    const std::vector<Place>& places() const { return places_; }
    const std::filesystem::path& folder() const { return folder_; }
    // Sub-folders first, then the files the selected filter passes; each group sorted by name
    // ignoring case; names starting with '.' are left out.
    const std::vector<Entry>& entries() const { return entries_; }
    int filter() const { return filter_; }   // index into request().filters, 0 when there are none
    // The last problem (an unreadable folder, a missing file, a bad name); empty when none.
    const std::string& error() const { return error_; }

    void setFilter(int index);
    // Shows `folder`; false (error() says why, the current folder stays) when it is not a readable folder.
    bool enter(const std::filesystem::path& folder);
    bool up();        // the parent folder; false at the root
    void refresh();   // reads the current folder again

    // What Enter in the path field, a double click on an entry or the Open/Save button does with
    // `text` (a name in folder(), a relative path, an absolute path or ~/...):
    // a folder is entered; in Open mode an existing file is chosen; in Save mode the file is chosen
    // (the selected filter's first extension added when the name has none) unless it exists, when
    // overwritePending() holds it until confirmOverwrite() or cancelOverwrite(). Anything else sets
    // error(). Returns whether something was chosen.
    bool submit(const std::string& text);
    const std::optional<std::filesystem::path>& overwritePending() const { return overwrite_; }
    void confirmOverwrite();
    void cancelOverwrite() { overwrite_.reset(); }
    // The file chosen (absolute), once submit() or confirmOverwrite() chose one.
    const std::optional<std::filesystem::path>& chosen() const { return chosen_; }

private:
    std::filesystem::path resolve(const std::string& text) const;

    FileDialogRequest request_;
    std::vector<Place> places_;
    std::filesystem::path folder_;
    std::vector<Entry> entries_;
    int filter_ = 0;
    std::string error_;
    std::optional<std::filesystem::path> overwrite_, chosen_;
};

}  // namespace momask::ui
