#pragma once
// Atomic file writing: every output (exports, caches, model files, projects) goes through here so a
// crash or a full disk never leaves a half-written file where a good one was.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace momask {

// Writes the concatenated `parts` to PATH.tmp, flushes, then renames it over `path`; creates the
// parent folder if needed. momask::Error naming the file on failure (the temporary file is removed).
void writeFileAtomically(const std::filesystem::path& path, const std::vector<std::string_view>& parts);
inline void writeFileAtomically(const std::filesystem::path& path, std::string_view text) {
    writeFileAtomically(path, std::vector<std::string_view>{text});
}

// The file's bytes; momask::Error naming the file when it cannot be read.
std::string readFileBytes(const std::filesystem::path& path);

}  // namespace momask
