#pragma once
// Where a native file chooser (the desktop portal, zenity or kdialog) is: still open, answered with
// a file, cancelled by the user, or unavailable (no portal, no program, it failed), in which case
// the next chooser in the order is tried.
#include <filesystem>
#include <string>

namespace momask::ui {

struct FileDialogAnswer {
    enum class Status { Pending, Chosen, Cancelled, Unavailable };
    Status status = Status::Pending;
    std::filesystem::path file;   // Chosen: an absolute path
    std::string reason;           // Unavailable: why, for the log and the notification
};

}  // namespace momask::ui
