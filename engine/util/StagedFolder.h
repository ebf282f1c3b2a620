#pragma once
// A folder that appears whole or not at all: every command that writes a new folder (finetune,
// dataset build into a new folder, dataset import) writes into a partial folder beside the final one
// and renames it at the end, so a run that fails leaves neither a half-made output nor anything that
// blocks the corrected rerun.
//
//   StagedFolder staged(out);            // refuses when `out` exists (an empty folder is fine)
//   write into staged.path() ...         // OUT_PARENT/.OUT_NAME.partial-<pid>
//   staged.commit();                     // renamed to `out` (one rename on the same file system)
// Without commit() the destructor removes the partial folder (an exception, an early return). A
// process killed outright leaves its .partial-<pid> folder; it never blocks a later run, and the
// next StagedFolder for the same `final` removes it once no process with that id is running (a
// folder whose id belongs to a live process, possibly another job writing it, is left alone).
#include <filesystem>
#include <string>

namespace momask {

class StagedFolder {
public:
    // momask::Error "FINAL: already exists; <advice>" when `final` exists and is not an empty folder;
    // creates the parent folders and the partial folder (replacing a stale one of this process id),
    // and removes the partial folders for `final` left by processes that no longer run.
    explicit StagedFolder(std::filesystem::path final, const std::string& advice = "choose a new folder");
    ~StagedFolder();
    StagedFolder(const StagedFolder&) = delete;
    StagedFolder& operator=(const StagedFolder&) = delete;

    const std::filesystem::path& path() const { return partial_; }    // where to write
    const std::filesystem::path& final() const { return final_; }
    bool committed() const { return committed_; }

    // Renames the partial folder to `final`; momask::Error naming both paths on failure (the partial
    // folder then stays until destruction, which removes it). At most once.
    void commit();

private:
    std::filesystem::path final_, partial_;
    std::string advice_;
    bool committed_ = false;
};

// The partial folder a StagedFolder for `final` in this process uses (tests).
std::filesystem::path stagedFolderPath(const std::filesystem::path& final);

}  // namespace momask
