#pragma once
// File helpers of the data room: whole-file reading of the small side files (captions, labels)
// and atomic writing of outputs (cache, summary).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace momask::data {

// The file's bytes; momask::Error naming the file when it cannot be read.
std::string readTextFile(const std::filesystem::path& path);
// Writes the concatenated `parts` to PATH.tmp, then renames it over `path` (readers never see a
// partial file); momask::Error naming the file on failure (the temporary file is removed).
void writeFileAtomic(const std::filesystem::path& path, const std::vector<std::string_view>& parts);
// Lines without their "\n" or "\r\n"; a last line without newline counts, a final newline adds none.
std::vector<std::string> splitLines(const std::string& text);
// Without leading and trailing spaces, tabs, CR and LF.
std::string trim(const std::string& text);

}  // namespace momask::data
