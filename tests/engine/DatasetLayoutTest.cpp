#include <gtest/gtest.h>

#include "DatasetTestFixtures.h"
#include "TestData.h"
#include "engine/data/BandaiLabels.h"
#include "engine/data/DatasetScan.h"
#include "engine/data/PlainLayout.h"
#include "engine/util/Error.h"

namespace momask::data {
namespace {

namespace fs = std::filesystem;

// The message of the momask::Error that `action` throws ("" when it throws none).
template <typename Action>
std::string errorOf(Action action) {
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(DatasetLayout, FindsPlainAndBandaiTakesUnderOneRoot) {
    const fs::path root = test::scratchDir();
    const motion::Motion motion = test::fixtureMotion(10);
    test::writePlainTake(root / "studio" / "day1", "jump", motion, std::vector<std::string>{"a person jumps"});
    test::writePlainTake(root / "studio" / "day1", "kick", motion, std::nullopt, R"({"content": "kick"})");
    test::writePlainTake(root / "loose", "idle", motion, std::nullopt);
    test::writeBandaiDataset(root / "bandai" / "dataset-7", {"walk", "bow"}, {"normal", "tired"},
                             {{0, 0, 1, 10}, {1, 1, 1, 10}});
    fs::remove(root / "bandai" / "dataset-7" / "data" / "dataset-7_bow_tired_001.bvh");
    test::writeText(root / ".cache" / "hidden.bvh", "not a take");

    const DatasetScan scan = scanDataset(root);
    ASSERT_EQ(scan.takes.size(), 4u);
    EXPECT_EQ(scan.takes[0].relative, "bandai/dataset-7/data/dataset-7_walk_normal_001.bvh");
    EXPECT_EQ(scan.takes[0].layout, Layout::BandaiNamco);
    EXPECT_EQ(scan.takes[0].dataset, "dataset-7");
    EXPECT_EQ(scan.takes[0].bandaiCfg, root / "bandai" / "dataset-7" / "cfg");
    EXPECT_EQ(scan.takes[1].relative, "loose/idle.bvh");
    EXPECT_EQ(scan.takes[1].layout, Layout::Plain);
    EXPECT_TRUE(scan.takes[1].captionFile.empty());
    EXPECT_EQ(scan.takes[2].relative, "studio/day1/jump.bvh");
    EXPECT_EQ(scan.takes[2].dataset, "day1");
    EXPECT_EQ(scan.takes[2].captionFile, root / "studio" / "day1" / "jump.txt");
    EXPECT_TRUE(scan.takes[2].labelFile.empty());
    EXPECT_EQ(scan.takes[3].labelFile, root / "studio" / "day1" / "kick.json");

    ASSERT_EQ(scan.skipped.size(), 1u);
    EXPECT_EQ(scan.skipped[0].path, "bandai/dataset-7/data/dataset-7_bow_tired_001.json");
    EXPECT_NE(scan.skipped[0].reason.find("dataset-7_bow_tired_001.bvh is missing"), std::string::npos);

    // Inputs: 4 BVH, 1 caption file, 2 json beside takes, the orphan json, 2 cfg files.
    EXPECT_EQ(scan.inputs.size(), 10u);
    EXPECT_THROW(scanDataset(root / "absent"), Error);
}

TEST(DatasetLayout, BandaiBvhWithoutLabelIsReported) {
    const fs::path root = test::scratchDir() / "dataset-3";
    test::writeBandaiDataset(root, {"run"}, {"normal"}, {{0, 0, 1, 10}});
    fs::remove(root / "data" / "dataset-3_run_normal_001.json");
    const DatasetScan scan = scanDataset(root);
    EXPECT_TRUE(scan.takes.empty());
    ASSERT_EQ(scan.skipped.size(), 1u);
    EXPECT_NE(scan.skipped[0].reason.find("no label file dataset-3_run_normal_001.json"), std::string::npos);
}

TEST(DatasetLayout, BandaiLabelsReadCfgAndValidateJson) {
    const fs::path root = test::scratchDir() / "dataset-1";
    test::writeText(root / "cfg" / "content_label.txt", "dataset-1_walk\r\ndataset-1_walk-back\ndataset-1_bow");   // no final newline
    test::writeText(root / "cfg" / "style_label.txt", "dataset-1_normal\ndataset-1_not-confident\n\n");
    const BandaiLabels labels = BandaiLabels::load(root / "cfg");
    EXPECT_EQ(labels.dataset(), "dataset-1");
    EXPECT_EQ(labels.contents(), (std::vector<std::string>{"walk", "walk-back", "bow"}));
    EXPECT_EQ(labels.styles(), (std::vector<std::string>{"normal", "not-confident"}));

    const fs::path good = root / "data" / "dataset-1_walk-back_not-confident_002.json";
    const ClipLabels parsed = labels.parse(R"({"content": 1, "style": 1})", good);
    EXPECT_EQ(parsed.content, "walk-back");
    EXPECT_EQ(parsed.style, "not-confident");
    // Names outside the pattern are not checked against.
    EXPECT_EQ(labels.parse(R"({"content": 2, "style": 0})", root / "data" / "extra.json").content, "bow");

    const auto fails = [&](const std::string& json, const std::vector<std::string>& parts) {
        const std::string message = errorOf([&] { labels.parse(json, good); });
        ASSERT_FALSE(message.empty()) << json;
        EXPECT_NE(message.find(good.string()), std::string::npos) << message;
        for (const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
    };
    fails(R"({"content": 1, "style": )", {"not valid JSON"});
    fails(R"([1, 1])", {"expected an object"});
    fails(R"({"style": 1})", {"field \"content\"", "missing"});
    fails(R"({"content": "walk-back", "style": 1})", {"field \"content\"", "integer"});
    fails(R"({"content": 1, "style": 5})", {"field \"style\"", "index 5", "outside 0..1"});
    fails(R"({"content": 0, "style": 1})", {"field \"content\"", "\"walk\"", "content_label.txt line 1", "file name says \"walk-back\""});
    fails(R"({"content": 1, "style": 0})", {"field \"style\"", "file name says \"not-confident\""});
}

TEST(DatasetLayout, BrokenBandaiCfgNamesFileAndLine) {
    const fs::path cfg = test::scratchDir() / "cfg";
    test::writeText(cfg / "content_label.txt", "dataset-1_walk\n\ndataset-1_run\n");
    test::writeText(cfg / "style_label.txt", "dataset-1_normal\n");
    std::string message = errorOf([&] { BandaiLabels::load(cfg); });
    EXPECT_NE(message.find("content_label.txt:2: empty line"), std::string::npos) << message;

    test::writeText(cfg / "content_label.txt", "dataset-1_walk\n");
    test::writeText(cfg / "style_label.txt", "dataset-1_normal\ndataset-2_happy\n");
    message = errorOf([&] { BandaiLabels::load(cfg); });
    EXPECT_NE(message.find("style_label.txt:2: prefix \"dataset-2\""), std::string::npos) << message;

    test::writeText(cfg / "style_label.txt", "normal\n");
    message = errorOf([&] { BandaiLabels::load(cfg); });
    EXPECT_NE(message.find("style_label.txt:1: expected \"dataset-N_<label>\""), std::string::npos) << message;
}

TEST(DatasetLayout, PlainCaptionsAndLabels) {
    const fs::path dir = test::scratchDir();
    test::writeText(dir / "a.txt", "  A person waves.  \r\n\r\nThe person turns left.\n   \n");
    EXPECT_EQ(readCaptionFile(dir / "a.txt"), (std::vector<std::string>{"A person waves.", "The person turns left."}));

    const ClipLabels labels = parsePlainLabels(R"({"content": "walk", "style": "tired"})", dir / "a.json");
    EXPECT_EQ(labels.content, "walk");
    EXPECT_EQ(labels.style, "tired");
    EXPECT_EQ(parsePlainLabels(R"({"content": "bow"})", dir / "a.json").style, "");
    const std::string message = errorOf([&] { parsePlainLabels(R"({"content": 3})", dir / "a.json"); });
    EXPECT_NE(message.find("a.json: field \"content\": expected a non-empty label string"), std::string::npos) << message;
    EXPECT_NE(errorOf([&] { parsePlainLabels(R"({"style": "x"})", dir / "a.json"); }).find("missing"), std::string::npos);
    EXPECT_NE(errorOf([&] { readCaptionFile(dir / "absent.txt"); }).find("absent.txt: cannot open"), std::string::npos);
}

}  // namespace
}  // namespace momask::data
