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

}  // namespace momask::test

// Skips the current test with a clear message when the real mocap is not available.
#define MOMASK_REQUIRE_MOCAP(var)                                                                   \
    const auto var##_opt = ::momask::test::mocapDir();                                              \
    if (!var##_opt) GTEST_SKIP() << "needs ../shared/data (real mocap); not present on this machine"; \
    const std::filesystem::path var = *var##_opt
