#include "TestData.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include "engine/util/Error.h"

namespace momask::test {

std::optional<std::filesystem::path> mocapDir() {
    const char* dir = std::getenv("MOMASK_MOCAP_DIR");
    if (!dir || !*dir) return std::nullopt;
    const std::filesystem::path p(dir);
    if (!std::filesystem::exists(p / "bandai-namco" / "dataset-1" / "data")) return std::nullopt;
    return p;
}

std::filesystem::path scratchDir() {
    const char* base = std::getenv("MOMASK_TEST_TMP");
    const std::filesystem::path root = base && *base ? std::filesystem::path(base) : std::filesystem::temp_directory_path() / "momask-tests";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "unnamed";
    const std::filesystem::path dir = root / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

std::string errorOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace momask::test
