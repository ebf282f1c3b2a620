#include "engine/util/StagedFolder.h"

#include <system_error>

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

}  // namespace

fs::path stagedFolderPath(const fs::path& final) {
    const fs::path f = normalised(final);
    const fs::path parent = f.has_parent_path() ? f.parent_path() : fs::path(".");
    return parent / ("." + f.filename().string() + ".partial-" + std::to_string(::getpid()));
}

StagedFolder::StagedFolder(fs::path final, const std::string& advice)
    : final_(normalised(final)), partial_(stagedFolderPath(final)), advice_(advice) {
    if (final_.empty() || final_.filename() == "." || final_.filename() == "..")
        throw Error("'" + final.string() + "': not a folder name to write");
    if (blocks(final_)) throw Error(final_.string() + ": already exists; " + advice_);
    try {
        fs::create_directories(partial_.parent_path());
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
