#pragma once
// The app's file dialog: the desktop's native chooser when there is one, else the in-app browser.
// The order (docs/design/FILE-DIALOGS.md) is the XDG desktop portal, then zenity or kdialog
// (kdialog first on KDE) when on PATH, then the in-app FileBrowser. A chooser that turns out to be
// unavailable (no portal on the bus, the program failed) is skipped from then on and the next one
// opens at once. MOMASK_FILE_DIALOG=portal|zenity|kdialog|inapp forces one (the in-app browser
// still opens when the forced one is unavailable); tests force inapp. Never blocks the UI thread:
// the portal runs on a worker thread, zenity/kdialog as child processes, and poll() only looks.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ui/CommandFileChooser.h"
#include "ui/FileBrowser.h"
#include "ui/PortalFileChooser.h"

namespace momask::ui {

enum class FileChooserKind { Portal, Zenity, Kdialog, InApp };

class FileChooser {
public:
    // The order from MOMASK_FILE_DIALOG (see above) or the desktop (XDG_CURRENT_DESKTOP for KDE);
    // `warning` says when the variable holds an unknown value (the default order is used then).
    static std::vector<FileChooserKind> orderFromEnvironment(std::string& warning);
    static const char* name(FileChooserKind kind);   // "portal", "zenity", "kdialog", "in-app"

    explicit FileChooser(std::vector<FileChooserKind> order);
    // Called from another thread when a native chooser's answer arrives (main: glfwPostEmptyEvent,
    // which ends the UI loop's wait for events).
    void setWake(std::function<void()> wake) { wake_ = std::move(wake); }

    // Opens a dialog; false when one is already open. `places`: the in-app browser's side list.
    bool open(FileDialogRequest request, std::vector<FileBrowserModel::Place> places);
    bool isOpen() const { return request_.has_value(); }
    // Call every frame: polls the native chooser or draws the in-app browser. The chosen file, or
    // an empty path when the user cancelled, once, on the frame the dialog closes.
    std::optional<std::filesystem::path> poll();
    // Which chooser is showing the open dialog (the first of the order still available otherwise).
    FileChooserKind current() const;
    FileBrowser& browser() { return browser_; }
    // Why choosers were skipped ("portal: no D-Bus session bus"), oldest first.
    const std::vector<std::string>& skipped() const { return skipped_; }

private:
    void startNext();

    std::vector<FileChooserKind> order_;
    size_t next_ = 0;   // order_[next_] is the one in use / tried next
    std::optional<FileDialogRequest> request_;
    std::vector<FileBrowserModel::Place> places_;
    std::unique_ptr<PortalFileChooser> portal_;
    std::unique_ptr<CommandFileChooser> command_;
    FileBrowser browser_;
    std::vector<std::string> skipped_;
    std::function<void()> wake_;
};

}  // namespace momask::ui
