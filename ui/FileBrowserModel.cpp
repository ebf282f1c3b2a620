#include "ui/FileBrowserModel.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <system_error>

namespace momask::ui {
namespace fs = std::filesystem;
namespace {

std::string lowered(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

fs::path homeFolder() {
    const char* home = std::getenv("HOME");
    return home && *home ? fs::path(home) : fs::path();
}

bool isFolder(const fs::path& p) {
    std::error_code error;
    return !p.empty() && fs::is_directory(p, error);
}

}  // namespace

FileBrowserModel::FileBrowserModel(FileDialogRequest request, std::vector<Place> places)
    : request_(std::move(request)), places_(std::move(places)) {
    std::error_code error;
    const fs::path cwd = fs::current_path(error);
    if (!enter(isFolder(request_.folder) ? request_.folder : cwd)) enter(fs::path("/"));
    error_.clear();
}

std::vector<FileBrowserModel::Place> FileBrowserModel::placesFor(const std::vector<fs::path>& recentFiles) {
    std::vector<Place> places;
    auto add = [&](const std::string& label, const fs::path& folder) {
        if (!isFolder(folder)) return;
        std::error_code error;
        const fs::path canonical = fs::weakly_canonical(folder, error);
        const fs::path key = error ? folder : canonical;
        if (std::any_of(places.begin(), places.end(), [&](const Place& p) { return p.folder == key; })) return;
        places.push_back({label, key});
    };
    add("Home", homeFolder());
    std::error_code error;
    add("Working folder", fs::current_path(error));
    for (const fs::path& file : recentFiles) {
        const fs::path folder = file.parent_path();
        add(folder.filename().empty() ? folder.string() : folder.filename().string(), folder);
    }
    return places;
}

void FileBrowserModel::setFilter(int index) {
    if (index < 0 || index >= static_cast<int>(request_.filters.size())) return;
    filter_ = index;
    refresh();
}

bool FileBrowserModel::enter(const fs::path& folder) {
    std::error_code error;
    const fs::path absolute = fs::weakly_canonical(fs::absolute(folder, error), error);
    if (error || !isFolder(absolute)) {
        error_ = folder.string() + ": not a folder";
        return false;
    }
    std::vector<Entry> entries;
    fs::directory_iterator it(absolute, error);
    if (error) {
        error_ = folder.string() + ": cannot be read (" + error.message() + ")";
        return false;
    }
    const FileFilter* filter = request_.filters.empty() ? nullptr : &request_.filters[filter_];
    for (; it != fs::directory_iterator(); it.increment(error)) {
        if (error) break;
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code statError;
        const bool dir = it->is_directory(statError);
        if (!dir && filter && !filter->matches(name)) continue;
        const std::uintmax_t bytes = dir ? 0 : it->file_size(statError);
        entries.push_back({name, dir, statError ? 0 : bytes});
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        if (a.folder != b.folder) return a.folder;
        const std::string la = lowered(a.name), lb = lowered(b.name);
        return la != lb ? la < lb : a.name < b.name;
    });
    folder_ = absolute;
    entries_ = std::move(entries);
    error_.clear();
    return true;
}

bool FileBrowserModel::up() {
    if (folder_ == folder_.root_path()) return false;
    return enter(folder_.parent_path());
}

void FileBrowserModel::refresh() { enter(folder_); }

fs::path FileBrowserModel::resolve(const std::string& text) const {
    if (text == "~") return homeFolder();
    if (text.rfind("~/", 0) == 0) return homeFolder() / text.substr(2);
    const fs::path p(text);
    return p.is_absolute() ? p : folder_ / p;
}

bool FileBrowserModel::submit(const std::string& text) {
    overwrite_.reset();
    if (text.empty()) {
        error_ = request_.mode == FileDialogMode::Save ? "Type a file name" : "Choose a file";
        return false;
    }
    fs::path path = resolve(text).lexically_normal();
    if (isFolder(path)) {
        enter(path);
        return false;
    }
    std::error_code error;
    if (request_.mode == FileDialogMode::Open) {
        if (!fs::is_regular_file(path, error)) {
            error_ = text + ": no such file";
            return false;
        }
        chosen_ = path;
        error_.clear();
        return true;
    }
    if (path.filename().empty() || path.filename() == "." || path.filename() == "..") {
        error_ = text + ": not a file name";
        return false;
    }
    if (!isFolder(path.parent_path())) {
        error_ = path.parent_path().string() + ": no such folder";
        return false;
    }
    if (!request_.filters.empty() && path.extension().empty() && !request_.filters[filter_].extensions.empty())
        path += request_.filters[filter_].extensions.front();
    error_.clear();
    if (fs::exists(path, error)) {
        if (isFolder(path)) {
            error_ = path.string() + " is a folder";
            return false;
        }
        overwrite_ = path;
        return false;
    }
    chosen_ = path;
    return true;
}

void FileBrowserModel::confirmOverwrite() {
    if (!overwrite_) return;
    chosen_ = *overwrite_;
    overwrite_.reset();
}

}  // namespace momask::ui
