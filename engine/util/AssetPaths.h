#pragma once
// Where the shipped assets (assets/ in the source tree: models, characters, prompts) are found from
// the running executable, in this order:
//   installed:   EXE_DIR/../share/momask/RELATIVE   (`cmake --install build --prefix P`: P/bin/momask)
//   build tree:  SOURCE/assets/RELATIVE             when EXE_DIR is inside the build folder the
//                                                   executable was built in, wherever that folder is
//                                                   (`cmake -B /elsewhere`); both paths compiled in
// An installed copy never falls back to the source tree, so an incomplete install is an error.
#include <filesystem>
#include <vector>

namespace momask {

// The folder of the running executable (from /proc/self/exe). Throws momask::Error if unknown.
std::filesystem::path executableDirectory();

// The build folder and the source tree's assets/ folder this code was compiled for.
struct BuildTree {
    std::filesystem::path binaryDir, assetsDir;
    static BuildTree compiledIn();
};

// The places `relative` is looked for by an executable in `executableDir`, in order (see above).
std::vector<std::filesystem::path> assetCandidates(const std::filesystem::path& executableDir, const std::filesystem::path& relative,
                                                   const BuildTree& tree = BuildTree::compiledIn());

// The first existing candidate for `relative` (e.g. "characters/default.glb") for the running
// executable; throws momask::Error naming every candidate when none exists.
std::filesystem::path findAsset(const std::filesystem::path& relative);

}  // namespace momask
