// A folder of a user's takes into the plain layout on our skeleton: retargeted or only resampled,
// captions from side files or a descriptions table, labels for drafting, broken takes skipped.
#include "engine/timeline/TakeImport.h"

#include <gtest/gtest.h>

#include "Mannequin.h"
#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/data/DatasetBuilder.h"
#include "engine/data/PlainLayout.h"
#include "engine/motion/Bvh.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::timeline {
namespace {

namespace fs = std::filesystem;

TEST(TakeImport, RetargetsOtherSkeletonsKeepsOursAndWritesCaptionsOrLabels) {
    const fs::path scratch = test::scratchDir(), src = scratch / "takes", out = scratch / "imported";
    fs::create_directories(src / "session");
    motion::writeBvh(test::walkingMotion(test::cmuLikeCharacter(), 120, 60.0f), src / "cmu_walk.bvh");
    motion::writeBvh(test::wavingMotion(test::bandaiLikeCharacter(), 90, 30.0f), src / "session" / "ours_wave.bvh");
    writeFileAtomically(src / "session" / "ours_wave.txt", "a person waves\r\nwaving the right hand\n");
    motion::writeBvh(test::walkingMotion(test::bandaiLikeCharacter(), 240, 60.0f), src / "session" / "plain.bvh");
    writeFileAtomically(src / "broken.bvh", "HIERARCHY\nROOT Hips\n{\n");
    writeFileAtomically(scratch / "descriptions.tsv", "clip\tsubject\tdescription\ncmu_walk\t131\tStart Walk Stop\n\n");

    TakeImportOptions options;
    options.source = src;
    options.out = out;
    options.descriptions = scratch / "descriptions.tsv";
    const TakeImportReport report = importTakes(options, test::bandaiMannequin());

    ASSERT_EQ(report.takes.size(), 3u);
    ASSERT_EQ(report.skipped.size(), 1u);
    EXPECT_EQ(report.skipped[0].path, "broken.bvh");
    EXPECT_NE(report.skipped[0].reason.find("broken.bvh"), std::string::npos) << report.skipped[0].reason;
    EXPECT_EQ(report.takes[0].path, "cmu_walk.bvh");
    EXPECT_TRUE(report.takes[0].retargeted);
    EXPECT_EQ(report.takes[0].frames, 60) << "120 frames at 60 fps are 60 at 30 fps";
    EXPECT_EQ(report.takes[1].path, "session/ours_wave.bvh");
    EXPECT_FALSE(report.takes[1].retargeted);
    EXPECT_EQ(report.takes[1].captions, 2);
    EXPECT_EQ(report.takes[2].frames, 120);
    EXPECT_EQ(report.takes[2].captions, 0);

    const motion::Motion cmu = motion::readBvh(out / "cmu_walk.bvh");
    EXPECT_EQ(cmu.jointCount(), test::bandaiLikeCharacter().skeleton.jointCount());
    EXPECT_FLOAT_EQ(cmu.fps(), 30.0f);
    EXPECT_EQ(data::readCaptionFile(out / "cmu_walk.txt"), std::vector<std::string>{"Start Walk Stop"});
    EXPECT_EQ(data::readCaptionFile(out / "session" / "ours_wave.txt"),
              (std::vector<std::string>{"a person waves", "waving the right hand"}));
    EXPECT_EQ(data::readPlainLabels(out / "session" / "plain.json").content, "move");
    EXPECT_FALSE(fs::exists(out / "broken.bvh"));

    // The result is a dataset: human captions kept, the unlabelled take's captions drafted.
    data::DatasetBuildOptions build;
    build.root = out;
    build.mirror = false;
    const data::Dataset dataset = data::DatasetBuilder(build).build().dataset;
    EXPECT_EQ(dataset.takes, 3);
    EXPECT_TRUE(dataset.skipped.empty());
    for (const data::Clip& clip : dataset.clips) {
        ASSERT_FALSE(clip.captions.empty()) << clip.id;
        EXPECT_EQ(clip.captions.front().human, clip.source != "session/plain.bvh") << clip.id;
    }
}

TEST(TakeImport, ALinkedTakeKeepsTheLinksPathAndSideFiles) {
    const fs::path scratch = test::scratchDir(), src = scratch / "takes", out = scratch / "imported";
    fs::create_directories(scratch / "archive");
    fs::create_directories(src);
    motion::writeBvh(test::wavingMotion(test::bandaiLikeCharacter(), 60, 30.0f), scratch / "archive" / "bow_01.bvh");
    writeFileAtomically(scratch / "archive" / "bow_01.json", "{\"content\": 6}");   // another layout's labels
    fs::create_symlink(scratch / "archive" / "bow_01.bvh", src / "bow_01.bvh");
    writeFileAtomically(src / "bow_01.json", "{\"content\": \"bow\", \"style\": \"old\"}");

    TakeImportOptions options;
    options.source = src;
    options.out = out;
    const TakeImportReport report = importTakes(options, test::bandaiMannequin());

    ASSERT_EQ(report.takes.size(), 1u) << (report.skipped.empty() ? "" : report.skipped[0].reason);
    EXPECT_EQ(report.takes[0].path, "bow_01.bvh");
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / "bow_01.bvh")));
    EXPECT_EQ(data::readPlainLabels(out / "bow_01.json").style, "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(scratch / "archive"), fs::directory_iterator()), 2)
        << "nothing is written beside the link's target";
}

TEST(TakeImport, ADescriptionsTableWithoutItsColumnsNamesTheFileAndLine) {
    const fs::path scratch = test::scratchDir();
    fs::create_directories(scratch / "takes");
    writeFileAtomically(scratch / "bad.tsv", "name\ttext\n");
    writeFileAtomically(scratch / "short.tsv", "clip\tdescription\nonly-a-name\n");
    TakeImportOptions options;
    options.source = scratch / "takes";
    options.out = scratch / "out";
    options.descriptions = scratch / "bad.tsv";
    const std::string header = test::errorOf([&] { importTakes(options, test::bandaiMannequin()); });
    EXPECT_NE(header.find("bad.tsv:1: the header must name"), std::string::npos) << header;
    options.descriptions = scratch / "short.tsv";
    const std::string row = test::errorOf([&] { importTakes(options, test::bandaiMannequin()); });
    EXPECT_NE(row.find("short.tsv:2: expected a clip name and a description"), std::string::npos) << row;
    options.descriptions.clear();
    options.source = scratch / "missing";
    EXPECT_NE(test::errorOf([&] { importTakes(options, test::bandaiMannequin()); }).find("not a folder of BVH takes"),
              std::string::npos);
}

// Issue 16, item 6: OUT appears whole or not at all.
TEST(TakeImport, AFailedImportLeavesNoFolderAndTheCorrectedRerunWritesIt) {
    const fs::path scratch = test::scratchDir(), src = scratch / "takes", out = scratch / "imported";
    writeFileAtomically(src / "broken.bvh", "HIERARCHY\nROOT Hips\n{\n");
    TakeImportOptions options;
    options.source = src;
    options.out = out;
    const std::string none = test::errorOf([&] { importTakes(options, test::bandaiMannequin()); });
    EXPECT_NE(none.find(src.string() + ": no take could be imported (broken.bvh: "), std::string::npos) << none;
    const auto onlyInputs = [&] {
        std::vector<std::string> names;
        for (const fs::directory_entry& entry : fs::directory_iterator(scratch)) names.push_back(entry.path().filename().string());
        EXPECT_EQ(names, std::vector<std::string>{"takes"}) << "no OUT, no partial folder";
    };
    onlyInputs();
    options.descriptions = scratch / "missing.tsv";
    EXPECT_THROW(importTakes(options, test::bandaiMannequin()), Error);
    onlyInputs();

    options.descriptions.clear();
    motion::writeBvh(test::wavingMotion(test::bandaiLikeCharacter(), 90, 30.0f), src / "wave.bvh");
    const TakeImportReport report = importTakes(options, test::bandaiMannequin());   // the same OUT
    ASSERT_EQ(report.takes.size(), 1u);
    EXPECT_EQ(report.skipped.size(), 1u);
    EXPECT_TRUE(fs::is_regular_file(out / "wave.bvh"));
    EXPECT_TRUE(fs::is_regular_file(out / "wave.json")) << "labels for a take without captions";
    EXPECT_EQ(std::distance(fs::directory_iterator(scratch), fs::directory_iterator()), 2) << "takes/ and imported/";

    const std::string again = test::errorOf([&] { importTakes(options, test::bandaiMannequin()); });
    EXPECT_EQ(again, out.string() + ": already exists; choose a new --out folder (or delete this one to import again)");
}

}  // namespace
}  // namespace momask::timeline
