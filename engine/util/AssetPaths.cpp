#include "engine/util/AssetPaths.h"

#include <algorithm>
#include <string>

#include "engine/util/Error.h"

namespace momask {

namespace fs = std::filesystem;

namespace {

// True when `path` is `folder` or inside it (both made absolute and normal, symlinks resolved).
bool isInside(const fs::path& path, const fs::path& folder) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(path, ec);
    fs::path f = fs::weakly_canonical(folder, ec);
    if (ec || f.empty()) return false;
    if (f.filename().empty()) f = f.parent_path();   // "build/" names the folder "build"
    return std::mismatch(f.begin(), f.end(), p.begin(), p.end()).first == f.end();
}

}  // namespace

fs::path executableDirectory() {
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (error) throw Error(std::string("cannot find the running executable (/proc/self/exe): ") + error.message());
    return exe.parent_path();
}

BuildTree BuildTree::compiledIn() { return {MOMASK_BUILD_DIR, MOMASK_SOURCE_ASSETS_DIR}; }

std::vector<fs::path> assetCandidates(const fs::path& executableDir, const fs::path& relative, const BuildTree& tree) {
    std::vector<fs::path> candidates = {(executableDir / ".." / "share" / "momask" / relative).lexically_normal()};
    if (!tree.binaryDir.empty() && isInside(executableDir, tree.binaryDir))
        candidates.push_back((tree.assetsDir / relative).lexically_normal());
    return candidates;
}

fs::path findAsset(const fs::path& relative) {
    const std::vector<fs::path> candidates = assetCandidates(executableDirectory(), relative);
    for (const fs::path& candidate : candidates)
        if (fs::exists(candidate)) return candidate;
    std::string tried;
    for (const fs::path& candidate : candidates) tried += (tried.empty() ? "" : " or ") + candidate.string();
    throw Error("missing asset: nothing at " + tried);
}

}  // namespace momask
