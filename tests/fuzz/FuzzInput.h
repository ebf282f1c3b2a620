#pragma once
// What every harness shares: the input as a file for the readers that take a path (one per process,
// rewritten for each input, in $TMPDIR or /tmp), and the rule every reader must keep — any input
// gives a result or a momask::Error; any other exception escapes to libFuzzer as a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace momask::fuzz {

inline std::filesystem::path inputFile(const uint8_t* data, size_t size, const std::string& extension) {
    const char* tmp = std::getenv("TMPDIR");
    const std::filesystem::path file = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
                                       ("momask-fuzz-" + std::to_string(::getpid()) + extension);
    std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return file;
}

inline std::string inputText(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

}  // namespace momask::fuzz
