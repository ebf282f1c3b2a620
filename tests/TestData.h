#pragma once
// Where tests find real mocap and scratch space; the message of an expected error.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace momask::test {

// The unpacked ../shared/data folder (bandai-namco/, cmu/, gltf-samples/), or nullopt when absent.
std::optional<std::filesystem::path> mocapDir();
// A fresh, empty scratch folder unique to the calling test.
std::filesystem::path scratchDir();
// The message of the momask::Error that `action` throws, or "(no error)" when it throws none.
std::string errorOf(const std::function<void()>& action);
// This process's peak resident size so far (VmHWM of /proc/self/status) in MB; 0 where unknown.
// A reader's memory use is the growth across the call (an upper bound where an earlier test peaked higher).
double peakResidentMegabytes();
// The source tree's assets/ folder (the shipped model and character).
std::filesystem::path assetsDir();

// Khronos' glTF validator on one file (scripts/gltf-validate.js with the npm package from
// scripts/setup.sh), or nullopt when node or the package is missing.
struct GltfValidation {
    bool clean = false;    // no errors and no warnings
    std::string report;    // the validator's summary line and messages
};
std::optional<GltfValidation> validateGltf(const std::filesystem::path& file);

}  // namespace momask::test

// Skips the current test with a clear message when the real mocap is not available.
#define MOMASK_REQUIRE_MOCAP(var)                                                                   \
    const auto var##_opt = ::momask::test::mocapDir();                                              \
    if (!var##_opt) GTEST_SKIP() << "needs ../shared/data (real mocap); not present on this machine"; \
    const std::filesystem::path var = *var##_opt

// Validates `file` with Khronos' glTF validator, or skips the test with a message where it is absent.
#define MOMASK_EXPECT_VALID_GLTF(file)                                                                        \
    do {                                                                                                      \
        const auto validation = ::momask::test::validateGltf(file);                                           \
        if (!validation) GTEST_SKIP() << "needs Khronos' gltf-validator (npm; scripts/setup.sh installs it)"; \
        EXPECT_TRUE(validation->clean) << validation->report;                                                 \
    } while (0)
