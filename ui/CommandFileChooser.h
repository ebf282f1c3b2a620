#pragma once
// A native file chooser run as a child process: zenity (GTK) or kdialog (KDE), started with the
// request's title, filters and start folder; the chosen path comes back on its standard output.
// Never blocks: poll() reads the pipe without waiting and reaps the child when it exits; a watcher
// thread only waits for the pipe to close and then calls `wake`, so that a UI loop sleeping until
// the next event polls at once. The child is killed if the chooser is destroyed while it is open.
#include <atomic>
#include <functional>
#include <string>
#include <thread>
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

    CommandFileChooser(Program program, const FileDialogRequest& request, std::function<void()> wake = {});   // starts it
    ~CommandFileChooser();
    CommandFileChooser(const CommandFileChooser&) = delete;
    CommandFileChooser& operator=(const CommandFileChooser&) = delete;

    // Pending while the program runs; then Chosen (exit 0 with a path), Cancelled (exit 1) or
    // Unavailable (it could not start, was killed or failed otherwise).
    FileDialogAnswer poll();

private:
    FileDialogAnswer finish(int status);

    void watch(std::function<void()> wake);

    pid_t pid_ = -1;
    int out_ = -1;          // read end of the child's stdout
    std::string output_;
    FileDialogAnswer answer_;
    std::atomic<bool> stop_{false};
    std::thread watcher_;   // joined before out_ is closed
};

}  // namespace momask::ui
