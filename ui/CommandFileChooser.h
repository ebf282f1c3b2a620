#pragma once
// A native file chooser run as a child process: zenity (GTK) or kdialog (KDE), started with the
// request's title, filters and start folder; the chosen path comes back on its standard output.
// Never blocks: poll() reads the pipe without waiting and reaps the child when it exits. The child
// is killed if the chooser is destroyed while it is open.
#include <string>
#include <vector>
#include <sys/types.h>

#include "ui/FileDialogAnswer.h"
#include "ui/FileDialogRequest.h"

namespace momask::ui {

class CommandFileChooser {
public:
    enum class Program { Zenity, Kdialog };

    // The program's full path when it is on PATH, else empty.
    static std::string find(Program program);
    // The program's command line for `request` (argv[0] is the program's name).
    static std::vector<std::string> arguments(Program program, const FileDialogRequest& request);

    CommandFileChooser(Program program, const FileDialogRequest& request);   // starts it
    ~CommandFileChooser();
    CommandFileChooser(const CommandFileChooser&) = delete;
    CommandFileChooser& operator=(const CommandFileChooser&) = delete;

    // Pending while the program runs; then Chosen (exit 0 with a path), Cancelled (exit 1) or
    // Unavailable (it could not start, was killed or failed otherwise).
    FileDialogAnswer poll();

private:
    FileDialogAnswer finish(int status);

    pid_t pid_ = -1;
    int out_ = -1;          // read end of the child's stdout
    std::string output_;
    FileDialogAnswer answer_;
};

}  // namespace momask::ui
