#include "engine/data/FilesUnder.h"

#include <algorithm>
#include <cctype>

#include "engine/util/Error.h"

namespace momask::data {

namespace fs = std::filesystem;

std::vector<fs::path> filesUnder(const fs::path& root) {
    std::vector<fs::path> files;
    std::error_code error;
    fs::recursive_directory_iterator it(root, error), end;
    for (; !error && it != end; it.increment(error)) {
        const std::string name = it->path().filename().string();
        if (it->is_directory()) {
            if (!name.empty() && name[0] == '.') it.disable_recursion_pending();
        } else if (it->is_regular_file()) {
            files.push_back(it->path());
        }
    }
    if (error) throw Error(root.string() + ": cannot list the folder: " + error.message());
    std::sort(files.begin(), files.end());
    return files;
}

bool hasExtension(const fs::path& file, const std::string& extension) {
    const std::string own = file.extension().string();
    return std::equal(own.begin(), own.end(), extension.begin(), extension.end(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
    });
}

bool isBvhFile(const fs::path& file) { return hasExtension(file, ".bvh"); }

std::vector<fs::path> bvhTakesUnder(const fs::path& root) {
    std::vector<fs::path> takes;
    for (const fs::path& file : filesUnder(root))
        if (isBvhFile(file)) takes.push_back(file.lexically_relative(root));   // still sorted: one prefix
    return takes;
}

}  // namespace momask::data
