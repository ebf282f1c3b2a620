#include <gtest/gtest.h>

#include "DatasetTestFixtures.h"
#include "TestData.h"
#include "engine/data/DatasetCache.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::data {
namespace {

namespace fs = std::filesystem;

// `clips` clips of `frames` frames each, cycling through small variations of every field.
Dataset syntheticDataset(int clips, int frames) {
    const motion::Motion base = test::fixtureMotion(frames);
    Dataset dataset;
    dataset.takes = clips;
    for (int c = 0; c < clips; ++c) {
        Clip clip;
        clip.id = "take" + std::to_string(c) + (c % 2 ? "#mirror" : "");
        clip.source = "folder/take" + std::to_string(c) + ".bvh";
        clip.dataset = "folder";
        clip.scenario = "folder/s" + std::to_string(c % 7);
        clip.motion = base;
        clip.motion.rootPosition(0).x = static_cast<float>(c);   // distinct motions
        clip.motion.skeleton().setOffset(0, glm::vec3(0.0f, 90.0f + c % 3, 0.0f));   // a few skeletons
        clip.captions = {{"a person walks forward " + std::to_string(c), c % 3 == 0}, {"someone strolls", false}};
        if (c % 4) clip.labels = ClipLabels{"walk", c % 5 ? "tired" : ""};
        clip.firstFrame = c;
        clip.endFrame = c + frames;
        clip.mirrored = c % 2;
        clip.split = static_cast<Split>(c % kSplitCount);
        dataset.clips.push_back(std::move(clip));
    }
    dataset.skipped = {{"folder/bad.bvh", "folder/bad.bvh:3: expected HIERARCHY"}, {"folder/x.json", "no motion"}};
    return dataset;
}

std::string bytesOf(const fs::path& file) { return readFileBytes(file); }

std::string errorReading(const fs::path& file) {
    try {
        readDatasetCache(file);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(DatasetCache, RoundTripKeepsEveryField) {
    const fs::path file = test::scratchDir() / "dataset.bin";
    const Dataset dataset = syntheticDataset(12, 40);
    writeDatasetCache(dataset, 0x1234abcdull, file);
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));

    DatasetCacheHeader header;
    const Dataset loaded = readDatasetCache(file, &header);
    EXPECT_EQ(header.version, kDatasetCacheVersion);
    EXPECT_EQ(header.fingerprint, 0x1234abcdull);
    EXPECT_EQ(readDatasetCacheHeader(file).fingerprint, 0x1234abcdull);
    test::expectSameDataset(dataset, loaded);

    // Rewriting replaces the file.
    writeDatasetCache(syntheticDataset(3, 5), 7, file);
    EXPECT_EQ(readDatasetCache(file).clips.size(), 3u);
}

TEST(DatasetCache, TruncatedCorruptAndForeignFilesGiveClearErrors) {
    const fs::path dir = test::scratchDir();
    const fs::path file = dir / "dataset.bin";
    writeDatasetCache(syntheticDataset(4, 20), 1, file);
    const std::string bytes = bytesOf(file);

    const auto variant = [&](const std::string& name, const std::string& content) {
        writeFileAtomically(dir / name, content);
        return errorReading(dir / name);
    };
    std::string message = variant("truncated.bin", bytes.substr(0, bytes.size() - 100));
    EXPECT_NE(message.find("truncated.bin: truncated dataset cache"), std::string::npos) << message;
    message = variant("short.bin", bytes.substr(0, 20));
    EXPECT_NE(message.find("short.bin: not a dataset cache"), std::string::npos) << message;

    std::string flipped = bytes;
    flipped[bytes.size() / 2] ^= 0x40;
    message = variant("flipped.bin", flipped);
    EXPECT_NE(message.find("flipped.bin: corrupt dataset cache: payload checksum mismatch"), std::string::npos) << message;

    std::string magic = bytes;
    magic[0] = 'X';
    message = variant("magic.bin", magic);
    EXPECT_NE(message.find("bad magic"), std::string::npos) << message;

    std::string version = bytes;
    version[8] = static_cast<char>(kDatasetCacheVersion + 1);
    message = variant("version.bin", version);
    EXPECT_NE(message.find("dataset cache version " + std::to_string(kDatasetCacheVersion + 1)), std::string::npos) << message;
    EXPECT_EQ(readDatasetCacheHeader(dir / "version.bin").version, kDatasetCacheVersion + 1);

    EXPECT_NE(errorReading(dir / "absent.bin").find("cannot open"), std::string::npos);
}

TEST(DatasetCache, LoadsThreeThousandClips) {
    // The size of the Bandai Namco data: ~3,000 clips, ~390 k frames of 21 joints. Load time is
    // `momask bench dataset` (docs/BENCHMARKS.md), not a timed test.
    const fs::path file = test::scratchDir() / "dataset.bin";
    writeDatasetCache(syntheticDataset(3000, 130), 1, file);
    const Dataset loaded = readDatasetCache(file);
    ASSERT_EQ(loaded.clips.size(), 3000u);
    EXPECT_EQ(loaded.clips[2999].motion.frameCount(), 130);
}

}  // namespace
}  // namespace momask::data
