#include <gtest/gtest.h>

#include <tuple>

#include "DatasetTestFixtures.h"
#include "TestData.h"
#include "engine/data/DatasetCache.h"
#include "engine/data/StableHash.h"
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

// A payload written field by field, for hand-made (malformed) caches.
struct Payload {
    std::string bytes;
    template <typename T>
    Payload& pod(T value) {
        bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
        return *this;
    }
    Payload& str(const std::string& text) {
        pod(static_cast<uint32_t>(text.size()));
        bytes += text;
        return *this;
    }
    Payload& oneJointSkeleton() {
        pod(uint32_t{1}).str("Hips").pod(int32_t{-1}).pod(glm::vec3(0.0f)).pod(uint8_t{0}).pod(glm::vec3(0.0f)).str("ZXY");
        return *this;
    }
};

// `payload` under a valid header (its size and checksum), so that only its contents are wrong.
std::string cacheHolding(const std::string& payload) {
    Payload file;
    file.bytes = "MMDSCACH";
    file.pod(kDatasetCacheVersion).pod(uint32_t{0}).pod(uint64_t{1}).pod(static_cast<uint64_t>(payload.size()));
    file.pod(checksum64(payload.data(), payload.size()));
    return file.bytes + payload;
}

// Issue 16: counts read from the file sized vectors before they were checked (an 858-byte file
// claiming 50 million captions took 2.1 GB).
TEST(DatasetCache, CountsAreCheckedAgainstTheBytesLeftBeforeAllocating) {
    const uint32_t huge = 0xFFFFFFFFu;
    Payload skeletons, joints, clips, captions, skipped;
    skeletons.pod(uint32_t{0}).pod(huge).pod(uint64_t{0});
    joints.pod(uint32_t{0}).pod(uint32_t{1}).pod(huge).pod(uint64_t{0});
    clips.pod(uint32_t{0}).pod(uint32_t{1}).oneJointSkeleton().pod(huge).pod(uint64_t{0});
    skipped.pod(uint32_t{0}).pod(uint32_t{0}).pod(uint32_t{0});
    skipped.pod(static_cast<uint64_t>(skipped.bytes.size() + 8)).pod(huge).str("a").str("b");
    // One clip record that claims 50 million captions and then ends.
    captions.pod(uint32_t{0}).pod(uint32_t{1}).oneJointSkeleton().pod(uint32_t{1});
    const uint64_t record = captions.bytes.size() + 16;
    Payload clip;
    clip.str("c").str("").str("").str("").pod(uint8_t{0}).pod(uint8_t{0}).pod(uint8_t{0}).pod(int32_t{0}).pod(int32_t{2}).pod(uint32_t{50000000});
    captions.pod(record).pod(record + clip.bytes.size());
    captions.bytes += clip.bytes;
    captions.pod(uint32_t{0});

    const fs::path dir = test::scratchDir();
    const double peakBefore = test::peakResidentMegabytes();
    for (const auto& [name, payload, expected] :
         {std::tuple<std::string, std::string, std::string>{"skeletons.bin", skeletons.bytes, "skeleton count 4294967295 needs at least 17179869180 bytes, only 8 remain"},
          {"joints.bin", joints.bytes, "skeleton joint count 4294967295 needs at least 158913789915 bytes, only 8 remain"},
          {"clips.bin", clips.bytes, "clip count 4294967295 needs at least 219043332045 bytes, only 8 remain"},
          {"captions.bin", captions.bytes, "caption count 50000000 needs at least 250000000 bytes, only 0 remain"},
          {"skipped.bin", skipped.bytes, "skipped count 4294967295 needs at least 34359738360 bytes, only 10 remain"}}) {
        writeFileAtomically(dir / name, cacheHolding(payload));
        const std::string message = errorReading(dir / name);
        EXPECT_NE(message.find(name + ": corrupt cache at payload byte "), std::string::npos) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
    EXPECT_LE(test::peakResidentMegabytes() - peakBefore, 256.0);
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
