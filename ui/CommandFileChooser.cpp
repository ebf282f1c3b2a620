#include "ui/CommandFileChooser.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace momask::ui {
namespace {

const char* programName(CommandFileChooser::Program p) { return p == CommandFileChooser::Program::Zenity ? "zenity" : "kdialog"; }

std::string startPath(const FileDialogRequest& r) {
    std::error_code error;
    std::filesystem::path folder = r.folder.empty() ? std::filesystem::current_path(error) : r.folder;
    if (r.mode == FileDialogMode::Save && !r.fileName.empty()) return (folder / r.fileName).string();
    return folder.string() + "/";
}

}  // namespace

std::string CommandFileChooser::find(Program program) {
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/bin:/bin";
    size_t start = 0;
    while (start <= dirs.size()) {
        const size_t end = std::min(dirs.find(':', start), dirs.size());
        const std::string dir = dirs.substr(start, end - start);
        const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + programName(program);
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
        start = end + 1;
    }
    return {};
}

std::vector<std::string> CommandFileChooser::arguments(Program program, const FileDialogRequest& r) {
    const bool save = r.mode == FileDialogMode::Save;
    std::vector<std::string> args = {programName(program)};
    if (program == Program::Zenity) {
        args.push_back("--file-selection");
        if (save) {
            args.push_back("--save");
            args.push_back("--confirm-overwrite");   // ignored by newer zenity, which always asks
        }
        if (!r.title.empty()) args.push_back("--title=" + r.title);
        args.push_back("--filename=" + startPath(r));
        for (const FileFilter& f : r.filters) {
            std::string patterns;
            for (const std::string& ext : f.extensions) patterns += " *" + ext;
            args.push_back("--file-filter=" + f.name + " |" + (patterns.empty() ? " *" : patterns));
        }
        return args;
    }
    args.push_back(save ? "--getsavefilename" : "--getopenfilename");
    args.push_back(startPath(r));
    std::string filter;   // kdialog: "Name (*.a *.b)" entries separated by newlines
    for (const FileFilter& f : r.filters) filter += (filter.empty() ? "" : "\n") + f.label();
    args.push_back(filter.empty() ? "All files (*)" : filter);
    if (!r.title.empty()) {
        args.push_back("--title");
        args.push_back(r.title);
    }
    return args;
}

CommandFileChooser::CommandFileChooser(Program program, const FileDialogRequest& request, std::function<void()> wake) {
    const std::string exe = find(program);
    if (exe.empty()) {
        answer_ = {FileDialogAnswer::Status::Unavailable, {}, std::string(programName(program)) + " is not on PATH"};
        return;
    }
    int pipeFds[2];
    if (::pipe2(pipeFds, O_CLOEXEC) != 0) {
        answer_ = {FileDialogAnswer::Status::Unavailable, {}, std::string("pipe: ") + std::strerror(errno)};
        return;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDOUT_FILENO);
    const std::vector<std::string> args = arguments(program, request);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int rc = posix_spawn(&pid_, exe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipeFds[1]);
    if (rc != 0) {
        ::close(pipeFds[0]);
        pid_ = -1;
        answer_ = {FileDialogAnswer::Status::Unavailable, {}, exe + ": " + std::strerror(rc)};
        return;
    }
    out_ = pipeFds[0];
    ::fcntl(out_, F_SETFL, ::fcntl(out_, F_GETFL) | O_NONBLOCK);
    if (wake) watcher_ = std::thread([this, w = std::move(wake)] { watch(w); });
}

// Waits (100 ms at a time, to notice stop_) for the child's end of the pipe to close, then wakes
// the UI. Reads nothing: poll() on the UI thread does.
void CommandFileChooser::watch(std::function<void()> wake) {
    pollfd p{out_, 0, 0};   // POLLHUP is reported without being asked for
    while (!stop_) {
        p.revents = 0;
        if (::poll(&p, 1, 100) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL))) {
            wake();
            return;
        }
    }
}

CommandFileChooser::~CommandFileChooser() {
    stop_ = true;
    if (watcher_.joinable()) watcher_.join();
    if (pid_ > 0) {
        ::kill(pid_, SIGTERM);
        ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
}

FileDialogAnswer CommandFileChooser::poll() {
    if (pid_ <= 0) return answer_;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(out_, buffer, sizeof buffer);
        if (n > 0) output_.append(buffer, static_cast<size_t>(n));
        if (n <= 0) break;
    }
    int status = 0;
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == 0) return answer_;   // still open
    pid_ = -1;
    for (ssize_t n; (n = ::read(out_, buffer, sizeof buffer)) > 0;) output_.append(buffer, static_cast<size_t>(n));
    return finish(done < 0 ? -1 : status);
}

FileDialogAnswer CommandFileChooser::finish(int status) {
    while (!output_.empty() && (output_.back() == '\n' || output_.back() == '\r')) output_.pop_back();
    if (status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0 && !output_.empty()) {
        std::error_code error;
        answer_ = {FileDialogAnswer::Status::Chosen, std::filesystem::absolute(output_, error), {}};
    } else if (status >= 0 && WIFEXITED(status) && (WEXITSTATUS(status) == 1 || WEXITSTATUS(status) == 0)) {
        answer_ = {FileDialogAnswer::Status::Cancelled, {}, {}};
    } else {
        answer_ = {FileDialogAnswer::Status::Unavailable, {},
                   status >= 0 && WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status)) : "was killed"};
    }
    return answer_;
}

}  // namespace momask::ui
