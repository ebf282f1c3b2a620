// Annotating a plain-layout folder: captions edited, drafts accepted, takes flagged, and what a
// save writes is what the dataset builder then reads.
#include "engine/data/AnnotationSet.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/data/DatasetBuilder.h"
#include "engine/data/PlainLayout.h"
#include "engine/motion/Bvh.h"
#include "engine/util/AtomicFile.h"

namespace momask::data {
namespace {

namespace fs = std::filesystem;

class Annotation : public testing::Test {
protected:
    void SetUp() override {
        root = test::scratchDir() / "takes";
        fs::create_directories(root / "day1");
        const test::SyntheticCharacter c = test::bandaiLikeCharacter();
        motion::writeBvh(test::walkingMotion(c, 90, 30.0f), root / "day1" / "walk.bvh");
        writeFileAtomically(root / "day1" / "walk.txt", "a person walks\n");
        motion::writeBvh(test::wavingMotion(c, 90, 30.0f), root / "wave.bvh");
        writeFileAtomically(root / "wave.json", "{\"content\": \"wave-right-hand\"}");
    }
    fs::path root;
};

TEST_F(Annotation, EditsAreSavedAsCaptionAndFlagFilesTheBuilderReads) {
    AnnotationSet set = AnnotationSet::open(root);
    ASSERT_EQ(set.size(), 2);
    EXPECT_EQ(set.takes()[0].relative, "day1/walk.bvh");
    EXPECT_EQ(set.takes()[0].captions, std::vector<std::string>{"a person walks"});
    ASSERT_TRUE(set.takes()[1].labels.has_value());
    EXPECT_EQ(set.takes()[1].labels->content, "wave-right-hand");
    EXPECT_EQ(set.motion(1).frameCount(), 90);

    set.setCaption(0, 0, "a person walks forward\nat an easy pace");
    set.addCaption(0, "  ");
    EXPECT_EQ(set.modifiedCount(), 1);
    set.draft(1, 2, 7);
    ASSERT_EQ(set.takes()[1].drafts.size(), 2u);
    const std::string accepted = set.takes()[1].drafts[1];
    EXPECT_NE(accepted.find("right"), std::string::npos) << "drafted from the wave's labels and motion: " << accepted;
    set.acceptDraft(1, 1);
    EXPECT_EQ(set.takes()[1].drafts.size(), 1u);
    set.save(0);
    set.save(1);
    EXPECT_EQ(set.modifiedCount(), 0);
    EXPECT_EQ(readCaptionFile(root / "day1" / "walk.txt"), std::vector<std::string>{"a person walks forward at an easy pace"})
        << "one caption per line; the empty one is dropped";
    EXPECT_EQ(readCaptionFile(root / "wave.txt"), std::vector<std::string>{accepted});

    set.setFlagged(0, true);
    set.save(0);
    EXPECT_TRUE(fs::exists(root / "day1" / "walk.flagged"));
    DatasetBuildOptions options;
    options.root = root;
    options.mirror = false;
    const Dataset dataset = DatasetBuilder(options).build().dataset;
    ASSERT_EQ(dataset.clips.size(), 1u) << "the flagged take is left out";
    EXPECT_EQ(dataset.clips[0].captions.front().text, accepted);
    EXPECT_TRUE(dataset.clips[0].captions.front().human);
    ASSERT_EQ(dataset.skipped.size(), 1u);
    EXPECT_NE(dataset.skipped[0].reason.find("flagged as bad"), std::string::npos) << dataset.skipped[0].reason;

    AnnotationSet reopened = AnnotationSet::open(root);
    EXPECT_TRUE(reopened.takes()[0].flagged);
    reopened.setFlagged(0, false);
    reopened.removeCaption(0, 0);
    reopened.save(0);
    EXPECT_FALSE(fs::exists(root / "day1" / "walk.flagged"));
    EXPECT_FALSE(fs::exists(root / "day1" / "walk.txt")) << "no caption left";
    EXPECT_NE(test::errorOf([&] { AnnotationSet::open(root / "missing"); }).find("not a folder of takes"), std::string::npos);
}

}  // namespace
}  // namespace momask::data
