#include "ui/FileChooser.h"

#include <algorithm>
#include <cstdlib>

namespace momask::ui {

std::vector<FileChooserKind> FileChooser::orderFromEnvironment(std::string& warning) {
    const char* forced = std::getenv("MOMASK_FILE_DIALOG");
    const std::string value = forced ? forced : "";
    if (value == "portal") return {FileChooserKind::Portal, FileChooserKind::InApp};
    if (value == "zenity") return {FileChooserKind::Zenity, FileChooserKind::InApp};
    if (value == "kdialog") return {FileChooserKind::Kdialog, FileChooserKind::InApp};
    if (value == "inapp") return {FileChooserKind::InApp};
    if (!value.empty()) warning = "MOMASK_FILE_DIALOG=" + value + " is not one of portal, zenity, kdialog, inapp; using the default order";
    const char* desktop = std::getenv("XDG_CURRENT_DESKTOP");
    const bool kde = desktop && std::string(desktop).find("KDE") != std::string::npos;
    if (kde) return {FileChooserKind::Portal, FileChooserKind::Kdialog, FileChooserKind::Zenity, FileChooserKind::InApp};
    return {FileChooserKind::Portal, FileChooserKind::Zenity, FileChooserKind::Kdialog, FileChooserKind::InApp};
}

const char* FileChooser::name(FileChooserKind kind) {
    switch (kind) {
        case FileChooserKind::Portal: return "portal";
        case FileChooserKind::Zenity: return "zenity";
        case FileChooserKind::Kdialog: return "kdialog";
        case FileChooserKind::InApp: return "in-app";
    }
    return "?";
}

FileChooser::FileChooser(std::vector<FileChooserKind> order) : order_(std::move(order)) {
    if (std::find(order_.begin(), order_.end(), FileChooserKind::InApp) == order_.end()) order_.push_back(FileChooserKind::InApp);
}

FileChooserKind FileChooser::current() const { return order_[std::min(next_, order_.size() - 1)]; }

bool FileChooser::open(FileDialogRequest request, std::vector<FileBrowserModel::Place> places) {
    if (isOpen()) return false;
    request_ = std::move(request);
    places_ = std::move(places);
    startNext();
    return true;
}

// Starts order_[next_]; a chooser that cannot even start (a program not on PATH) is skipped here.
void FileChooser::startNext() {
    for (;;) {
        const FileChooserKind kind = current();
        if (kind == FileChooserKind::Portal) {
            if (PortalFileChooser::sessionBusConfigured()) {
                portal_ = std::make_unique<PortalFileChooser>(*request_, wake_);
                return;
            }
            skipped_.push_back("portal: no D-Bus session bus");
        } else if (kind == FileChooserKind::Zenity || kind == FileChooserKind::Kdialog) {
            const auto program = kind == FileChooserKind::Zenity ? CommandFileChooser::Program::Zenity : CommandFileChooser::Program::Kdialog;
            if (!CommandFileChooser::find(program).empty()) {
                command_ = std::make_unique<CommandFileChooser>(program, *request_, wake_);
                return;
            }
            skipped_.push_back(std::string(name(kind)) + ": not on PATH");
        } else {
            browser_.open(*request_, places_);
            return;
        }
        ++next_;
    }
}

std::optional<std::filesystem::path> FileChooser::poll() {
    if (!request_) return std::nullopt;
    FileDialogAnswer a;
    if (portal_) a = portal_->poll();
    else if (command_) a = command_->poll();
    else if (std::optional<FileDialogAnswer> b = browser_.draw()) a = *b;
    if (a.status == FileDialogAnswer::Status::Pending) return std::nullopt;
    portal_.reset();
    command_.reset();
    if (a.status == FileDialogAnswer::Status::Unavailable) {
        skipped_.push_back(std::string(name(current())) + ": " + a.reason);
        ++next_;
        startNext();
        return std::nullopt;
    }
    request_.reset();
    return a.status == FileDialogAnswer::Status::Chosen ? a.file : std::filesystem::path();
}

}  // namespace momask::ui
