// The native file choosers without a desktop: zenity/kdialog replaced by scripts on PATH, and the
// XDG desktop portal by a FileChooser service of our own on a private D-Bus session bus (under
// Xvfb there is no portal). Also the order: an unavailable chooser falls through to the in-app one.
#include "ui/FileChooser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>

#include <dbus/dbus.h>

#include "TestData.h"

extern char** environ;

namespace momask::ui {
namespace {

namespace fs = std::filesystem;
using Status = FileDialogAnswer::Status;

// Sets an environment variable for one scope.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const std::string& value) : name_(name) {
        const char* old = std::getenv(name);
        if (old) old_ = old;
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (old_) ::setenv(name_, old_->c_str(), 1);
        else ::unsetenv(name_);
    }

private:
    const char* name_;
    std::optional<std::string> old_;
};

std::string readText(const fs::path& file) {
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeScript(const fs::path& file, const std::string& body) {
    std::ofstream(file) << "#!/bin/sh\n" << body;
    fs::permissions(file, fs::perms::owner_all);
}

template <typename Chooser>
FileDialogAnswer waitFor(Chooser& chooser, double seconds = 20.0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    FileDialogAnswer a = chooser.poll();
    while (a.status == Status::Pending && std::chrono::steady_clock::now() < end) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        a = chooser.poll();
    }
    return a;
}

FileDialogRequest bvhRequest(FileDialogMode mode, const fs::path& folder) {
    FileDialogRequest r;
    r.mode = mode;
    r.title = mode == FileDialogMode::Save ? "Export clip" : "Import BVH";
    r.filters = {{"BVH motion", {".bvh"}}};
    r.folder = folder;
    r.fileName = "walk.bvh";
    return r;
}

TEST(CommandFileChooser, ZenityAnswersThroughItsOutputWithoutBlocking) {
    const fs::path dir = test::scratchDir();
    fs::create_directories(dir / "bin");
    writeScript(dir / "bin" / "zenity", "printf '%s\\n' \"$@\" > '" + (dir / "args.txt").string() + "'\nsleep 0.3\necho '" +
                                            (dir / "chosen file.bvh").string() + "'\n");
    const ScopedEnv path("PATH", (dir / "bin").string() + ":" + std::getenv("PATH"));
    ASSERT_EQ(CommandFileChooser::find(CommandFileChooser::Program::Zenity), (dir / "bin" / "zenity").string());

    const auto start = std::chrono::steady_clock::now();
    std::atomic<int> wakes{0};
    CommandFileChooser chooser(CommandFileChooser::Program::Zenity, bvhRequest(FileDialogMode::Open, dir), [&] { ++wakes; });
    EXPECT_EQ(chooser.poll().status, Status::Pending);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.25) << "poll() must not wait for the dialog";
    const FileDialogAnswer a = waitFor(chooser);
    ASSERT_EQ(a.status, Status::Chosen) << a.reason;
    EXPECT_EQ(a.file, dir / "chosen file.bvh");
    for (int i = 0; i < 100 && wakes == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_EQ(wakes, 1) << "the UI loop is woken once the dialog is done";
    const std::string args = readText(dir / "args.txt");
    EXPECT_NE(args.find("--file-selection\n"), std::string::npos) << args;
    EXPECT_NE(args.find("--title=Import BVH\n"), std::string::npos) << args;
    EXPECT_NE(args.find("--file-filter=BVH motion | *.bvh\n"), std::string::npos) << args;
    EXPECT_NE(args.find("--filename=" + dir.string() + "/\n"), std::string::npos) << args;
    EXPECT_EQ(args.find("--save"), std::string::npos) << args;
}

TEST(CommandFileChooser, CancelFailureAndSaveArguments) {
    const fs::path dir = test::scratchDir();
    fs::create_directories(dir / "bin");
    const ScopedEnv path("PATH", (dir / "bin").string() + ":/usr/bin:/bin");
    writeScript(dir / "bin" / "zenity", "exit 1\n");
    CommandFileChooser cancelled(CommandFileChooser::Program::Zenity, bvhRequest(FileDialogMode::Open, dir));
    EXPECT_EQ(waitFor(cancelled).status, Status::Cancelled);

    writeScript(dir / "bin" / "kdialog", "exit 3\n");
    CommandFileChooser failed(CommandFileChooser::Program::Kdialog, bvhRequest(FileDialogMode::Open, dir));
    const FileDialogAnswer f = waitFor(failed);
    EXPECT_EQ(f.status, Status::Unavailable);
    EXPECT_NE(f.reason.find("status 3"), std::string::npos) << f.reason;

    const std::vector<std::string> save = CommandFileChooser::arguments(CommandFileChooser::Program::Zenity, bvhRequest(FileDialogMode::Save, dir));
    EXPECT_NE(std::find(save.begin(), save.end(), "--save"), save.end());
    EXPECT_NE(std::find(save.begin(), save.end(), "--filename=" + (dir / "walk.bvh").string()), save.end());
    const std::vector<std::string> kde = CommandFileChooser::arguments(CommandFileChooser::Program::Kdialog, bvhRequest(FileDialogMode::Save, dir));
    ASSERT_GE(kde.size(), 4u);
    EXPECT_EQ(kde[1], "--getsavefilename");
    EXPECT_EQ(kde[2], (dir / "walk.bvh").string());
    EXPECT_EQ(kde[3], "BVH motion (*.bvh)");
}

TEST(CommandFileChooser, AnOpenDialogIsClosedWhenTheChooserGoes) {
    const fs::path dir = test::scratchDir();
    fs::create_directories(dir / "bin");
    writeScript(dir / "bin" / "zenity", "echo $$ > '" + (dir / "pid.txt").string() + "'\nexec sleep 60\n");
    const ScopedEnv path("PATH", (dir / "bin").string() + ":/usr/bin:/bin");
    pid_t pid = 0;
    {
        CommandFileChooser chooser(CommandFileChooser::Program::Zenity, bvhRequest(FileDialogMode::Open, dir));
        for (int i = 0; i < 500 && readText(dir / "pid.txt").empty(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        pid = std::stoi(readText(dir / "pid.txt"));
        EXPECT_EQ(chooser.poll().status, Status::Pending);
    }
    EXPECT_NE(::kill(pid, 0), 0) << "the dialog's process outlived its chooser";
}

TEST(FileChooser, UnavailableChoosersFallThroughToTheInAppBrowser) {
    const fs::path dir = test::scratchDir();
    const ScopedEnv path("PATH", dir.string());   // no zenity, no kdialog
    const ScopedEnv bus("DBUS_SESSION_BUS_ADDRESS", "");
    const ScopedEnv runtime("XDG_RUNTIME_DIR", dir.string());   // no bus socket there
    FileChooser chooser({FileChooserKind::Portal, FileChooserKind::Zenity, FileChooserKind::Kdialog});
    ASSERT_TRUE(chooser.open(bvhRequest(FileDialogMode::Open, dir), {}));
    EXPECT_EQ(chooser.current(), FileChooserKind::InApp);
    EXPECT_TRUE(chooser.browser().isOpen());
    EXPECT_FALSE(chooser.open(bvhRequest(FileDialogMode::Open, dir), {})) << "one dialog at a time";
    ASSERT_EQ(chooser.skipped().size(), 3u);
    EXPECT_EQ(chooser.skipped()[0], "portal: no D-Bus session bus");
    EXPECT_EQ(chooser.skipped()[1], "zenity: not on PATH");
}

TEST(FileChooser, TheEnvironmentForcesOne) {
    std::string warning;
    {
        const ScopedEnv forced("MOMASK_FILE_DIALOG", "inapp");
        EXPECT_EQ(FileChooser::orderFromEnvironment(warning), std::vector<FileChooserKind>{FileChooserKind::InApp});
        EXPECT_TRUE(warning.empty());
    }
    {
        const ScopedEnv forced("MOMASK_FILE_DIALOG", "zenity");
        EXPECT_EQ(FileChooser::orderFromEnvironment(warning), (std::vector<FileChooserKind>{FileChooserKind::Zenity, FileChooserKind::InApp}));
    }
    {
        const ScopedEnv forced("MOMASK_FILE_DIALOG", "");
        const ScopedEnv desktop("XDG_CURRENT_DESKTOP", "KDE");
        const std::vector<FileChooserKind> order = FileChooser::orderFromEnvironment(warning);
        ASSERT_EQ(order.size(), 4u);
        EXPECT_EQ(order[0], FileChooserKind::Portal);
        EXPECT_EQ(order[1], FileChooserKind::Kdialog) << "kdialog before zenity on KDE";
    }
    const ScopedEnv forced("MOMASK_FILE_DIALOG", "gtk");
    EXPECT_EQ(FileChooser::orderFromEnvironment(warning).front(), FileChooserKind::Portal);
    EXPECT_NE(warning.find("gtk"), std::string::npos);
}

TEST(PortalFileChooser, FileUrisBecomePaths) {
    EXPECT_EQ(PortalFileChooser::pathOfUri("file:///home/a%20b/walk%2B1.bvh"), "/home/a b/walk+1.bvh");
    EXPECT_EQ(PortalFileChooser::pathOfUri("file://localhost/tmp/x.bvh"), "/tmp/x.bvh");
    EXPECT_EQ(PortalFileChooser::pathOfUri("https://example.org/x.bvh"), "");
    EXPECT_EQ(PortalFileChooser::pathOfUri("file://host/x.bvh"), "");
}

// A private session bus (dbus-daemon) for one test, its socket in a short folder of /tmp (a Unix
// socket's path has at most 107 bytes; scratch folders are longer).
class PrivateBus {
public:
    PrivateBus() {
        char folder[] = "/tmp/momask-bus-XXXXXX";
        if (!::mkdtemp(folder)) return;
        folder_ = folder;
        socket_ = folder_ / "bus";
        address_ = "unix:path=" + socket_.string();
        const std::string addressArg = "--address=" + address_;
        const char* argv[] = {"dbus-daemon", "--session", "--nofork", "--nopidfile", addressArg.c_str(), nullptr};
        if (posix_spawnp(&pid_, "dbus-daemon", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) pid_ = -1;
        for (int i = 0; pid_ > 0 && i < 500 && !fs::exists(socket_); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ~PrivateBus() {
        if (pid_ > 0) {
            ::kill(pid_, SIGTERM);
            ::waitpid(pid_, nullptr, 0);
        }
        std::error_code error;
        if (!folder_.empty()) fs::remove_all(folder_, error);
    }
    bool running() const { return pid_ > 0 && fs::exists(socket_); }
    const std::string& address() const { return address_; }

private:
    fs::path folder_, socket_;
    std::string address_;
    pid_t pid_ = -1;
};

// org.freedesktop.portal.Desktop's FileChooser as xdg-desktop-portal answers it: OpenFile/SaveFile
// return the Request path made of the caller's name and handle_token, then a Response signal on it
// carries `code` (0 chosen, 1 cancelled) and the chosen file's URI. Records the call.
class FakePortal {
public:
    FakePortal(const std::string& address, dbus_uint32_t code, std::string uri) : code_(code), uri_(std::move(uri)) {
        DBusError error;
        dbus_error_init(&error);
        c_ = dbus_connection_open_private(address.c_str(), &error);
        if (c_ && dbus_bus_register(c_, &error) &&
            dbus_bus_request_name(c_, "org.freedesktop.portal.Desktop", DBUS_NAME_FLAG_DO_NOT_QUEUE, &error) == DBUS_REQUEST_NAME_REPLY_PRIMARY_OWNER)
            thread_ = std::thread([this] { serve(); });
        dbus_error_free(&error);
    }
    ~FakePortal() {
        stop_ = true;
        if (thread_.joinable()) thread_.join();
        if (c_) {
            dbus_connection_close(c_);
            dbus_connection_unref(c_);
        }
    }
    bool serving() const { return thread_.joinable(); }
    std::string method, title, token, currentName, firstFilter;

private:
    void serve() {
        while (!stop_ && dbus_connection_read_write(c_, 20)) {
            while (DBusMessage* m = dbus_connection_pop_message(c_)) {
                if (dbus_message_is_method_call(m, "org.freedesktop.portal.FileChooser", "OpenFile") ||
                    dbus_message_is_method_call(m, "org.freedesktop.portal.FileChooser", "SaveFile"))
                    answer(m);
                dbus_message_unref(m);
            }
        }
    }
    void answer(DBusMessage* call) {
        method = dbus_message_get_member(call);
        DBusMessageIter it, dict;
        dbus_message_iter_init(call, &it);
        dbus_message_iter_next(&it);   // parent window
        const char* text = nullptr;
        dbus_message_iter_get_basic(&it, &text);
        title = text;
        dbus_message_iter_next(&it);
        for (dbus_message_iter_recurse(&it, &dict); dbus_message_iter_get_arg_type(&dict) == DBUS_TYPE_DICT_ENTRY; dbus_message_iter_next(&dict)) {
            DBusMessageIter entry, value;
            dbus_message_iter_recurse(&dict, &entry);
            const char* key = nullptr;
            dbus_message_iter_get_basic(&entry, &key);
            dbus_message_iter_next(&entry);
            dbus_message_iter_recurse(&entry, &value);
            const std::string k = key;
            if ((k == "handle_token" || k == "current_name") && dbus_message_iter_get_arg_type(&value) == DBUS_TYPE_STRING) {
                dbus_message_iter_get_basic(&value, &text);
                (k == "handle_token" ? token : currentName) = text;
            } else if (k == "current_filter" && dbus_message_iter_get_arg_type(&value) == DBUS_TYPE_STRUCT) {
                DBusMessageIter filter;
                dbus_message_iter_recurse(&value, &filter);
                dbus_message_iter_get_basic(&filter, &text);
                firstFilter = text;
            }
        }
        std::string sender = dbus_message_get_sender(call) + 1;
        std::replace(sender.begin(), sender.end(), '.', '_');
        const std::string handle = "/org/freedesktop/portal/desktop/request/" + sender + "/" + token;
        DBusMessage* reply = dbus_message_new_method_return(call);
        const char* handlePath = handle.c_str();
        dbus_message_append_args(reply, DBUS_TYPE_OBJECT_PATH, &handlePath, DBUS_TYPE_INVALID);
        dbus_connection_send(c_, reply, nullptr);
        dbus_message_unref(reply);

        std::this_thread::sleep_for(std::chrono::milliseconds(200));   // the user picks a file
        DBusMessage* response = dbus_message_new_signal(handle.c_str(), "org.freedesktop.portal.Request", "Response");
        dbus_message_set_destination(response, dbus_message_get_sender(call));
        DBusMessageIter args, results, entry, variant, uris;
        dbus_message_iter_init_append(response, &args);
        dbus_message_iter_append_basic(&args, DBUS_TYPE_UINT32, &code_);
        dbus_message_iter_open_container(&args, DBUS_TYPE_ARRAY, "{sv}", &results);
        dbus_message_iter_open_container(&results, DBUS_TYPE_DICT_ENTRY, nullptr, &entry);
        const char* key = "uris";
        dbus_message_iter_append_basic(&entry, DBUS_TYPE_STRING, &key);
        dbus_message_iter_open_container(&entry, DBUS_TYPE_VARIANT, "as", &variant);
        dbus_message_iter_open_container(&variant, DBUS_TYPE_ARRAY, "s", &uris);
        const char* uri = uri_.c_str();
        if (code_ == 0) dbus_message_iter_append_basic(&uris, DBUS_TYPE_STRING, &uri);
        dbus_message_iter_close_container(&variant, &uris);
        dbus_message_iter_close_container(&entry, &variant);
        dbus_message_iter_close_container(&results, &entry);
        dbus_message_iter_close_container(&args, &results);
        dbus_connection_send(c_, response, nullptr);
        dbus_connection_flush(c_);
        dbus_message_unref(response);
    }

    DBusConnection* c_ = nullptr;
    dbus_uint32_t code_;
    std::string uri_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

TEST(PortalFileChooser, AsksTheDesktopPortalAndReadsItsResponse) {
    const fs::path dir = test::scratchDir();
    PrivateBus bus;
    if (!bus.running()) GTEST_SKIP() << "dbus-daemon could not start a private bus";
    const ScopedEnv address("DBUS_SESSION_BUS_ADDRESS", bus.address());
    FakePortal portal(bus.address(), 0, "file://" + dir.string() + "/my%20walk.bvh");
    ASSERT_TRUE(portal.serving());

    std::atomic<int> wakes{0};
    PortalFileChooser chooser(bvhRequest(FileDialogMode::Save, dir), [&] { ++wakes; });
    EXPECT_EQ(chooser.poll().status, Status::Pending) << "the portal's answer comes later, on the worker";
    const FileDialogAnswer a = waitFor(chooser);
    ASSERT_EQ(a.status, Status::Chosen) << a.reason;
    EXPECT_EQ(wakes, 1) << "the UI loop is woken when the answer arrives";
    EXPECT_EQ(a.file, dir / "my walk.bvh");
    EXPECT_EQ(portal.method, "SaveFile");
    EXPECT_EQ(portal.title, "Export clip");
    EXPECT_EQ(portal.currentName, "walk.bvh");
    EXPECT_EQ(portal.firstFilter, "BVH motion");
    EXPECT_EQ(portal.token.rfind("momask", 0), 0u) << portal.token;
}

TEST(PortalFileChooser, ACancelledPortalDialogIsACancelAndNoPortalIsUnavailable) {
    const fs::path dir = test::scratchDir();
    PrivateBus bus;
    if (!bus.running()) GTEST_SKIP() << "dbus-daemon could not start a private bus";
    const ScopedEnv address("DBUS_SESSION_BUS_ADDRESS", bus.address());
    {
        PortalFileChooser none(bvhRequest(FileDialogMode::Open, dir));   // nobody owns the portal's name yet
        const FileDialogAnswer a = waitFor(none);
        EXPECT_EQ(a.status, Status::Unavailable);
        EXPECT_NE(a.reason.find("desktop portal"), std::string::npos) << a.reason;
    }
    FakePortal portal(bus.address(), 1, "");
    ASSERT_TRUE(portal.serving());
    PortalFileChooser chooser(bvhRequest(FileDialogMode::Open, dir));
    EXPECT_EQ(waitFor(chooser).status, Status::Cancelled);
    EXPECT_EQ(portal.method, "OpenFile");
}

}  // namespace
}  // namespace momask::ui
