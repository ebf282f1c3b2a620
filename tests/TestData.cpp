#include "TestData.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/util/Error.h"

namespace momask::test {

namespace {

// The environment variable `name`, else the location CMake compiled in.
std::string location(const char* name, const char* compiledIn) {
    const char* value = std::getenv(name);
    return value && *value ? value : compiledIn;
}

}  // namespace

double peakResidentMegabytes() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
    return 0.0;
}

std::optional<std::filesystem::path> mocapDir() {
    const std::string dir = location("MOMASK_MOCAP_DIR", MOMASK_MOCAP_DIR_DEFAULT);
    if (dir.empty()) return std::nullopt;
    const std::filesystem::path p(dir);
    if (!std::filesystem::exists(p / "bandai-namco" / "dataset-1" / "data")) return std::nullopt;
    return p;
}

std::filesystem::path scratchDir() {
    const std::filesystem::path root = location("MOMASK_TEST_TMP", MOMASK_TEST_TMP_DEFAULT);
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

std::filesystem::path assetsDir() { return location("MOMASK_ASSETS_DIR", MOMASK_ASSETS_DIR_DEFAULT); }

std::optional<GltfValidation> validateGltf(const std::filesystem::path& file) {
    const std::string script = location("MOMASK_GLTF_VALIDATOR", MOMASK_GLTF_VALIDATOR_DEFAULT);
    const std::string modules = location("MOMASK_NODE_MODULES", MOMASK_NODE_MODULES_DEFAULT);
    if (!std::filesystem::exists(std::filesystem::path(modules) / "gltf-validator" / "package.json")) return std::nullopt;
    if (std::system("node --version > /dev/null 2>&1") != 0) return std::nullopt;
    const std::string cmd = "NODE_PATH='" + modules + "' node '" + script + "' '" + file.string() + "' 2>&1";
    std::FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return std::nullopt;
    GltfValidation v;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe)) v.report += buffer.data();
    v.clean = pclose(pipe) == 0;
    return v;
}

}  // namespace momask::test
