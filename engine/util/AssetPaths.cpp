#include "engine/util/AssetPaths.h"

#include <string>

#include "engine/util/Error.h"

namespace momask {

std::filesystem::path executableDirectory() {
    std::error_code error;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) throw Error(std::string("cannot find the running executable (/proc/self/exe): ") + error.message());
    return exe.parent_path();
}

std::filesystem::path findAsset(const std::filesystem::path& relative) {
    const std::filesystem::path exe = executableDirectory();
    const std::filesystem::path installed = (exe / ".." / "share" / "momask" / relative).lexically_normal();
    const std::filesystem::path buildTree = (exe / ".." / ".." / "assets" / relative).lexically_normal();
    for (const std::filesystem::path& candidate : {installed, buildTree})
        if (std::filesystem::exists(candidate)) return candidate;
    throw Error("missing asset: neither " + installed.string() + " nor " + buildTree.string() + " exists");
}

}  // namespace momask
