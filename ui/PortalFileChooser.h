#pragma once
// The desktop's own file chooser through the XDG desktop portal: org.freedesktop.portal.FileChooser
// (OpenFile / SaveFile) on the session bus, which answers later with a Response signal on the
// Request object it returns. All D-Bus work runs on a worker thread with its own private
// connection; the UI thread only polls the answer. Destroying the chooser while the dialog is open
// closes it (Request.Close) and joins the worker.
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "ui/FileDialogAnswer.h"
#include "ui/FileDialogRequest.h"

namespace momask::ui {

class PortalFileChooser {
public:
    // Whether a session bus can be reached without starting one: DBUS_SESSION_BUS_ADDRESS is set or
    // $XDG_RUNTIME_DIR/bus exists (libdbus would otherwise try to autolaunch a bus through X11).
    static bool sessionBusConfigured();
    // "file:///a%20b/c.bvh" -> "/a b/c.bvh"; empty for a URI that is not a local file.
    static std::string pathOfUri(const std::string& uri);

    // Starts the worker; it calls `wake` (from its thread) once the answer is there, so that a UI
    // loop sleeping until the next event can be woken (glfwPostEmptyEvent).
    explicit PortalFileChooser(FileDialogRequest request, std::function<void()> wake = {});
    ~PortalFileChooser();
    PortalFileChooser(const PortalFileChooser&) = delete;
    PortalFileChooser& operator=(const PortalFileChooser&) = delete;

    // Pending until the portal answers; Unavailable when there is no bus, no portal or no
    // FileChooser on it (the D-Bus error is the reason).
    FileDialogAnswer poll();

private:
    void run(const FileDialogRequest& request);
    void answer(FileDialogAnswer a);

    std::function<void()> wake_;
    std::atomic<bool> stop_{false};
    std::mutex mutex_;
    FileDialogAnswer answer_;
    std::thread worker_;
};

}  // namespace momask::ui
