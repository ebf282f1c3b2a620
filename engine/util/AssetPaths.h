#pragma once
// Where the shipped assets (assets/ in the source tree) are found from the running executable:
//   installed:   EXE_DIR/../share/momask/RELATIVE   (PREFIX/bin/momask)
//   build tree:  EXE_DIR/../../assets/RELATIVE      (build/app/momask)
// The installed location wins when both exist.
#include <filesystem>

namespace momask {

// The folder of the running executable (from /proc/self/exe). Throws momask::Error if unknown.
std::filesystem::path executableDirectory();

// The first existing candidate for `relative` (e.g. "characters/default.glb"); throws
// momask::Error naming both candidates when neither exists.
std::filesystem::path findAsset(const std::filesystem::path& relative);

}  // namespace momask
