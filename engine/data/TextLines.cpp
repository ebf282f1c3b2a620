#include "engine/data/FileIo.h"

#include <cstdio>
#include <fstream>
#include <memory>

#include "engine/util/Error.h"

namespace momask::data {

std::string readTextFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw errorAt(path.string(), 0, "cannot open file");
    std::string text(static_cast<size_t>(in.tellg()), '\0');
    in.seekg(0);
    if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) throw errorAt(path.string(), 0, "read error");
    return text;
}

void writeFileAtomic(const std::filesystem::path& path, const std::vector<std::string_view>& parts) {
    std::filesystem::path temporary = path;
    temporary += ".tmp";
    std::unique_ptr<FILE, int (*)(FILE*)> out(std::fopen(temporary.c_str(), "wb"), &std::fclose);
    if (!out) throw errorAt(temporary.string(), 0, "cannot create file");
    bool written = true;
    for (std::string_view part : parts) written = written && std::fwrite(part.data(), 1, part.size(), out.get()) == part.size();
    if (!written || std::fclose(out.release()) != 0) {
        std::filesystem::remove(temporary);
        throw errorAt(temporary.string(), 0, "write failed (disk full?)");
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::filesystem::remove(temporary);
        throw errorAt(path.string(), 0, "cannot replace file: " + error.message());
    }
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    size_t begin = 0;
    while (begin < text.size()) {
        size_t end = text.find('\n', begin);
        if (end == std::string::npos) end = text.size();
        size_t stop = end;
        if (stop > begin && text[stop - 1] == '\r') --stop;
        lines.push_back(text.substr(begin, stop - begin));
        begin = end + 1;
    }
    return lines;
}

std::string trim(const std::string& text) {
    const char* space = " \t\r\n";
    const size_t first = text.find_first_not_of(space);
    if (first == std::string::npos) return {};
    return text.substr(first, text.find_last_not_of(space) - first + 1);
}

}  // namespace momask::data
