// The reader on the real mocap (skips without MOMASK_MOCAP_DIR): Bandai Namco datasets 1 and 2, CMU.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/ForwardKinematics.h"

using namespace momask;
using motion::Motion;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kBandaiJoints = {
    "Hips",       "Spine",      "Chest",      "Neck",       "Head",       "Shoulder_L", "UpperArm_L",
    "LowerArm_L", "Hand_L",     "Shoulder_R", "UpperArm_R", "LowerArm_R", "Hand_R",     "UpperLeg_L",
    "LowerLeg_L", "Foot_L",     "Toes_L",     "UpperLeg_R", "LowerLeg_R", "Foot_R",     "Toes_R"};

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The raw channel rows of a file, read independently of the reader: [frames][channels].
std::vector<std::vector<float>> rawRows(const std::string& text) {
    std::vector<std::vector<float>> rows;
    std::istringstream in(text.substr(text.find("Frame Time:")));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::vector<float> values{std::istream_iterator<float>(row), std::istream_iterator<float>()};
        if (!values.empty()) rows.push_back(std::move(values));
    }
    return rows;
}

int declaredFrames(const std::string& text) { return std::atoi(text.c_str() + text.find("Frames:") + 7); }

std::vector<fs::path> bvhFiles(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".bvh") out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}

glm::quat zxyDegrees(const float* v) {
    return glm::angleAxis(glm::radians(v[0]), glm::vec3(0, 0, 1)) * glm::angleAxis(glm::radians(v[1]), glm::vec3(1, 0, 0)) *
           glm::angleAxis(glm::radians(v[2]), glm::vec3(0, 1, 0));
}

void expectBandaiClip(const fs::path& path) {
    SCOPED_TRACE(path.filename().string());
    const Motion m = motion::readBvh(path);
    ASSERT_EQ(m.jointCount(), 21);
    for (int j = 0; j < 21; ++j) {
        EXPECT_EQ(m.skeleton().joint(j).name, kBandaiJoints[j]);
        EXPECT_EQ(m.skeleton().joint(j).rotationOrder, "ZXY");
    }
    EXPECT_EQ(m.skeleton().parent(0), -1);
    EXPECT_EQ(m.frameCount(), declaredFrames(slurp(path)));
    EXPECT_EQ(m.fps(), 30.0f);
    const float hips = motion::forwardKinematics(m, 0).positions[0].y;
    EXPECT_GE(hips, 78.0f);
    EXPECT_LE(hips, 96.0f);
}

}  // namespace

TEST(BvhRealData, BandaiDatasetOneSample) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const auto files = bvhFiles(mocap / "bandai-namco" / "dataset-1" / "data");
    ASSERT_EQ(files.size(), 174u);
    for (size_t i = 0; i < files.size(); i += 10) expectBandaiClip(files[i]);
}

TEST(BvhRealData, BandaiDatasetTwoSample) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const auto files = bvhFiles(mocap / "bandai-namco" / "dataset-2" / "data");
    ASSERT_EQ(files.size(), 2902u);
    for (size_t i = 0; i < files.size(); i += 100) expectBandaiClip(files[i]);
}

TEST(BvhRealData, MovingCarrierRootsComposeWithHips) {
    // In these four clips joint_Root itself moves along Z; folding it into Hips must keep every joint where
    // forward kinematics over the raw, unfolded 22-joint hierarchy puts it.
    MOMASK_REQUIRE_MOCAP(mocap);
    const fs::path dir = mocap / "bandai-namco" / "dataset-1" / "data";
    for (const std::string name : {"dash_normal_001", "run_normal_001", "walk-back_normal_001", "walk_normal_002"}) {
        SCOPED_TRACE(name);
        const fs::path path = dir / ("dataset-1_" + name + ".bvh");
        const std::string text = slurp(path);
        const auto rows = rawRows(text);
        const Motion m = motion::readBvh(path);
        ASSERT_EQ(static_cast<int>(rows.size()), m.frameCount());
        float carrierTravel = 0.0f, worst = 0.0f;
        for (int t = 0; t < m.frameCount(); ++t) {
            const std::vector<float>& row = rows[t];
            ASSERT_EQ(row.size(), 22u * 6u);
            carrierTravel = std::max(carrierTravel, std::abs(row[2] - rows[0][2]));
            // Raw joint r has channels [6r, 6r + 6): position XYZ, rotation ZXY; raw 0 is joint_Root, raw j + 1 is our j.
            std::vector<glm::vec3> position(22);
            std::vector<glm::quat> orientation(22);
            position[0] = {row[0], row[1], row[2]};
            orientation[0] = zxyDegrees(&row[3]);
            for (int j = 0; j < 21; ++j) {
                const int raw = j + 1, parent = m.skeleton().parent(j) + 1;
                position[raw] = position[parent] + orientation[parent] * glm::vec3(row[6 * raw], row[6 * raw + 1], row[6 * raw + 2]);
                orientation[raw] = orientation[parent] * zxyDegrees(&row[6 * raw + 3]);
            }
            const auto ours = motion::forwardKinematics(m, t).positions;
            for (int j = 0; j < 21; ++j) worst = std::max(worst, glm::length(ours[j] - position[j + 1]));
        }
        EXPECT_GT(carrierTravel, 1.0f) << "joint_Root should move in this clip";
        EXPECT_LT(worst, 1e-3f);
    }
}

TEST(BvhRealData, CmuFiles) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const std::pair<const char*, int> clips[] = {{"131_01.bvh", 994}, {"131_02.bvh", 1247}, {"131_03.bvh", 1102}};
    for (const auto& [name, frames] : clips) {
        SCOPED_TRACE(name);
        const Motion m = motion::readBvh(mocap / "cmu" / name);
        EXPECT_EQ(m.jointCount(), 31);
        EXPECT_EQ(m.frameCount(), frames);
        EXPECT_EQ(m.fps(), 120.0f);
        EXPECT_EQ(m.skeleton().joint(0).name, "Hips");
        EXPECT_EQ(m.skeleton().joint(0).rotationOrder, "ZYX");
        EXPECT_EQ(m.skeleton().joint(m.skeleton().require("LeftKnee")).rotationOrder, "ZYX");
        EXPECT_EQ(m.skeleton().joint(m.skeleton().require("LeftShoulder")).rotationOrder, "ZXY");
        const float hips = motion::forwardKinematics(m, 0).positions[0].y;   // CMU units, ~5.64 cm each
        EXPECT_GT(hips, 14.0f);
        EXPECT_LT(hips, 20.0f);
    }
}

TEST(BvhRealData, WriteThenReadKeepsARealClip) {
    MOMASK_REQUIRE_MOCAP(mocap);
    for (const fs::path& path : {mocap / "cmu" / "131_03.bvh", mocap / "bandai-namco" / "dataset-1" / "data" / "dataset-1_walk_normal_002.bvh"}) {
        const Motion m = motion::readBvh(path);
        const Motion back = motion::parseBvh(motion::formatBvh(m));
        EXPECT_TRUE(back.skeleton().sameAs(m.skeleton(), 1e-5f));
        const auto a = motion::jointPositions(m), b = motion::jointPositions(back);
        float worst = 0.0f;
        for (int t = 0; t < m.frameCount(); ++t)
            for (int j = 0; j < m.jointCount(); ++j) worst = std::max(worst, glm::length(a[t][j] - b[t][j]));
        EXPECT_LT(worst, 1e-3f) << path;
    }
}

// A benchmark, not part of the suite: --gtest_also_run_disabled_tests --gtest_filter='*EveryBandaiClip*'
TEST(BvhRealData, DISABLED_ReadsEveryBandaiClip) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const auto start = std::chrono::steady_clock::now();
    size_t files = 0, frames = 0;
    for (const char* dataset : {"dataset-1", "dataset-2"})
        for (const fs::path& path : bvhFiles(mocap / "bandai-namco" / dataset / "data")) {
            frames += motion::readBvh(path).frameCount();
            ++files;
        }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("[ timing ] read %zu Bandai files, %zu frames, in %.2f s\n", files, frames, seconds);
    EXPECT_EQ(files, 3076u);
}
