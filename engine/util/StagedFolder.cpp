#include "engine/util/StagedFolder.h"

#include <cerrno>
#include <string>
#include <system_error>

#include <signal.h>
#include <unistd.h>

#include "engine/util/Error.h"

namespace momask {

namespace fs = std::filesystem;

namespace {

// `final` without a trailing separator ("out/" names the folder "out").
fs::path normalised(const fs::path& final) {
    fs::path p = final.lexically_normal();
    if (p.has_relative_path() && p.filename().empty()) p = p.parent_path();
    return p;
}

bool blocks(const fs::path& final) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(final, ec);
    if (ec || !fs::exists(status)) return false;
    return !(fs::is_directory(status) && fs::is_empty(final, ec) && !ec);
}

// ".NAME.partial-" for `final` named NAME: the prefix of every partial folder of it.
std::string partialPrefix(const fs::path& final) { return "." + final.filename().string() + ".partial-"; }

// Removes the partial folders of `final` whose process id names no running process (killed runs).
void sweepAbandoned(const fs::path& final) {
    const fs::path parent = final.has_parent_path() ? final.parent_path() : fs::path(".");
    const std::string prefix = partialPrefix(final);
    std::error_code ec;
    for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        const std::string id = name.substr(prefix.size());
        if (id.empty() || id.size() > 9 || id.find_first_not_of("0123456789") != std::string::npos) continue;
        const pid_t pid = static_cast<pid_t>(std::stol(id));
        if (pid == ::getpid() || pid <= 0 || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
        std::error_code ignored;
        fs::remove_all(it->path(), ignored);
    }
}

}  // namespace

fs::path stagedFolderPath(const fs::path& final) {
    const fs::path f = normalised(final);
    const fs::path parent = f.has_parent_path() ? f.parent_path() : fs::path(".");
    return parent / (partialPrefix(f) + std::to_string(::getpid()));
}

StagedFolder::StagedFolder(fs::path final, const std::string& advice)
    : final_(normalised(final)), partial_(stagedFolderPath(final)), advice_(advice) {
    if (final_.empty() || final_.filename() == "." || final_.filename() == "..")
        throw Error("'" + final.string() + "': not a folder name to write");
    if (blocks(final_)) throw Error(final_.string() + ": already exists; " + advice_);
    try {
        fs::create_directories(partial_.parent_path());
        sweepAbandoned(final_);
        fs::remove_all(partial_);
        fs::create_directory(partial_);
    } catch (const fs::filesystem_error& e) {
        throw Error(partial_.string() + ": cannot create the folder to write " + final_.string() + " in (" + e.code().message() + ")");
    }
}

StagedFolder::~StagedFolder() {
    if (committed_) return;
    std::error_code ignored;
    fs::remove_all(partial_, ignored);
}

void StagedFolder::commit() {
    if (committed_) throw Error(final_.string() + ": already committed");
    if (blocks(final_)) throw Error(final_.string() + ": already exists (made while " + partial_.string() + " was written); " + advice_);
    std::error_code ec;
    fs::rename(partial_, final_, ec);
    if (ec) throw Error("cannot rename " + partial_.string() + " to " + final_.string() + ": " + ec.message());
    committed_ = true;
}

}  // namespace momask
