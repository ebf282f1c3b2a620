#pragma once
// Listing the files of a folder of takes, the one way the dataset scan, the take import and the
// annotation window all walk it: recursively, with linked files followed (linked folders are not
// entered: no cycles), not entering folders whose name starts with '.'; a take is a file whose
// extension is ".bvh" in any case.
#include <filesystem>
#include <string>
#include <vector>

namespace momask::data {

// Every regular file below `root`, sorted. momask::Error naming `root` when it cannot be listed.
std::vector<std::filesystem::path> filesUnder(const std::filesystem::path& root);
// Whether `file`'s extension is `extension` (".json"), in any case.
bool hasExtension(const std::filesystem::path& file, const std::string& extension);
bool isBvhFile(const std::filesystem::path& file);
// The takes below `root`, relative to it (lexically, so a linked take keeps the link's own path),
// sorted.
std::vector<std::filesystem::path> bvhTakesUnder(const std::filesystem::path& root);

}  // namespace momask::data
