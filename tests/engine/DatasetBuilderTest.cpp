#include <chrono>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "DatasetTestFixtures.h"
#include "SyntheticMotion.h"
#include "TestData.h"
#include "engine/data/BandaiLabels.h"
#include "engine/data/CaptionText.h"
#include "engine/data/DatasetBuilder.h"
#include "engine/data/DatasetCache.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::data {
namespace {

namespace fs = std::filesystem;

// A root with both layouts:
//   bandai/dataset-5: walk normal/tired (3 s), wave-left-hand normal (3 s), bow happy (30 s: segmented),
//     an orphan json (BVH removed) and a json whose content contradicts its file name;
//   plain/studio: jump (2 human captions), long (30 s, human captions: not segmented),
//     fast (60 fps, 2 s), labelled (labels, no captions: drafted), silent (neither: skipped).
fs::path writeMixedRoot() {
    const fs::path root = test::scratchDir() / "root";
    const fs::path bandai = root / "bandai" / "dataset-5";
    test::writeBandaiDataset(bandai, {"walk", "wave-left-hand", "bow"}, {"normal", "tired", "happy"},
                             {{0, 0, 1, 90}, {0, 1, 1, 90}, {1, 0, 1, 90}, {2, 2, 1, 900}, {2, 0, 1, 60}, {0, 2, 1, 60}});
    fs::remove(bandai / "data" / "dataset-5_bow_normal_001.bvh");
    test::writeText(bandai / "data" / "dataset-5_walk_happy_001.json", R"({"content": 2, "style": 2})");

    const fs::path studio = root / "plain" / "studio";
    test::writePlainTake(studio, "jump", test::fixtureMotion(45), std::vector<std::string>{"A person jumps.", "Someone turns left."});
    test::writePlainTake(studio, "long", test::fixtureMotion(900), std::vector<std::string>{"A person walks for a long time."});
    test::writePlainTake(studio, "fast", test::fixtureMotion(120, 60.0f), std::vector<std::string>{"A quick walk."});
    test::writePlainTake(studio, "labelled", test::fixtureMotion(60, 30.0f, true), std::nullopt,
                         R"({"content": "wave-right-hand", "style": "happy"})");
    test::writePlainTake(studio, "silent", test::fixtureMotion(30), std::nullopt);
    return root;
}

const Clip& clipById(const Dataset& dataset, const std::string& id) {
    for (const Clip& clip : dataset.clips)
        if (clip.id == id) return clip;
    throw std::runtime_error("no clip " + id);
}

std::string reasonFor(const Dataset& dataset, const std::string& path) {
    for (const SkippedFile& file : dataset.skipped)
        if (file.path == path) return file.reason;
    return "(not skipped)";
}

DatasetBuildOptions optionsFor(const fs::path& root, const fs::path& cache = {}) {
    DatasetBuildOptions options;
    options.root = root;
    options.cacheDir = cache;
    return options;
}

TEST(DatasetBuilder, BuildsBothLayoutsWithCaptionsMirrorsAndSegments) {
    const fs::path root = writeMixedRoot();
    const LoadedDataset built = DatasetBuilder(optionsFor(root)).build();
    const Dataset& dataset = built.dataset;
    EXPECT_EQ(built.origin, DatasetOrigin::Built);

    // Skipped, with reasons that name the file and the problem.
    ASSERT_EQ(dataset.skipped.size(), 3u);
    EXPECT_NE(reasonFor(dataset, "bandai/dataset-5/data/dataset-5_bow_normal_001.json").find("dataset-5_bow_normal_001.bvh is missing"),
              std::string::npos);
    const std::string contradiction = reasonFor(dataset, "bandai/dataset-5/data/dataset-5_walk_happy_001.bvh");
    EXPECT_NE(contradiction.find("dataset-5_walk_happy_001.json: field \"content\""), std::string::npos) << contradiction;
    EXPECT_NE(contradiction.find("file name says \"walk\""), std::string::npos) << contradiction;
    EXPECT_NE(reasonFor(dataset, "plain/studio/silent.bvh").find("no captions: silent.txt is missing"), std::string::npos);
    EXPECT_EQ(dataset.takes, 8);

    // Every original is followed by its mirrored copy, in the same split.
    ASSERT_EQ(dataset.clips.size() % 2, 0u);
    for (size_t i = 0; i < dataset.clips.size(); i += 2) {
        const Clip& original = dataset.clips[i];
        const Clip& mirror = dataset.clips[i + 1];
        EXPECT_FALSE(original.mirrored);
        EXPECT_TRUE(mirror.mirrored);
        EXPECT_EQ(mirror.id, original.id + "#mirror");
        EXPECT_EQ(mirror.split, original.split);
        EXPECT_EQ(mirror.scenario, original.scenario);
        EXPECT_EQ(mirror.motion.frameCount(), original.motion.frameCount());
        ASSERT_EQ(mirror.captions.size(), original.captions.size());
        for (size_t c = 0; c < original.captions.size(); ++c)
            EXPECT_EQ(mirror.captions[c].text, mirrorCaption(original.captions[c].text));
        EXPECT_EQ(original.motion.fps(), kDatasetFps);
        EXPECT_EQ(original.motion.jointCount(), 21);
    }

    // Bandai: labels from cfg, drafted captions, mirrored labels swap sides.
    const Clip& wave = clipById(dataset, "bandai/dataset-5/data/dataset-5_wave-left-hand_normal_001");
    EXPECT_EQ(wave.dataset, "dataset-5");
    EXPECT_EQ(wave.scenario, "dataset-5/wave-left-hand/normal");
    ASSERT_TRUE(wave.labels);
    EXPECT_EQ(wave.labels->content, "wave-left-hand");
    ASSERT_EQ(wave.captions.size(), 4u);
    for (const Caption& caption : wave.captions) {
        EXPECT_FALSE(caption.human);
        EXPECT_GT(wordCount(caption.text), 5);
    }
    EXPECT_EQ(clipById(dataset, wave.id + "#mirror").labels->content, "wave-right-hand");

    // The 30 s Bandai take is cut into contiguous 4-12 s clips.
    std::vector<const Clip*> bow;
    for (const Clip& clip : dataset.clips)
        if (!clip.mirrored && clip.source == "bandai/dataset-5/data/dataset-5_bow_happy_001.bvh") bow.push_back(&clip);
    ASSERT_GE(bow.size(), 3u);
    int expectedFirst = 0;
    for (const Clip* clip : bow) {
        EXPECT_EQ(clip->firstFrame, expectedFirst);
        EXPECT_EQ(clip->id, "bandai/dataset-5/data/dataset-5_bow_happy_001#" + std::to_string(clip->firstFrame) + "#" +
                                std::to_string(clip->endFrame));
        EXPECT_EQ(clip->motion.frameCount(), clip->endFrame - clip->firstFrame);
        EXPECT_GE(clip->motion.durationSeconds(), 4.0f);
        EXPECT_LE(clip->motion.durationSeconds(), 12.0f);
        EXPECT_EQ(clip->scenario, bow.front()->scenario);
        expectedFirst = clip->endFrame;
    }
    EXPECT_EQ(expectedFirst, 900);

    // Plain: human captions as written; a captioned long take stays whole; 60 fps is resampled.
    const Clip& jump = clipById(dataset, "plain/studio/jump");
    ASSERT_EQ(jump.captions.size(), 2u);
    EXPECT_EQ(jump.captions[1].text, "Someone turns left.");
    EXPECT_TRUE(jump.captions[1].human);
    EXPECT_EQ(clipById(dataset, "plain/studio/jump#mirror").captions[1].text, "Someone turns right.");
    EXPECT_EQ(jump.dataset, "studio");
    EXPECT_EQ(jump.scenario, "studio");
    EXPECT_FALSE(jump.labels);
    EXPECT_EQ(clipById(dataset, "plain/studio/long").motion.frameCount(), 900);
    EXPECT_EQ(clipById(dataset, "plain/studio/fast").motion.frameCount(), 60);
    const Clip& labelled = clipById(dataset, "plain/studio/labelled");
    EXPECT_EQ(labelled.scenario, "studio/wave-right-hand/happy");
    EXPECT_FALSE(labelled.captions.at(0).human);

    // Summary.
    const DatasetSummary& s = built.summary;
    EXPECT_EQ(s.takes, 8);
    EXPECT_EQ(s.segmentedTakes, 1);
    EXPECT_EQ(s.originals, s.mirrored);
    EXPECT_EQ(s.clips, static_cast<int>(dataset.clips.size()));
    EXPECT_EQ(s.contents, 4);   // dataset-5: walk, wave-left-hand, bow; studio: wave-right-hand
    EXPECT_NEAR(s.originalHours, (3 * 90 + 900 + 45 + 900 + 60 + 60) / 30.0 / 3600.0, 1e-9);
    EXPECT_NEAR(s.hours, 2 * s.originalHours, 1e-9);
    EXPECT_EQ(s.splits[0].clips + s.splits[1].clips + s.splits[2].clips, s.clips);
    EXPECT_NEAR(s.splits[0].hours + s.splits[1].hours + s.splits[2].hours, s.hours, 1e-9);
    EXPECT_GT(s.wordsPerCaption, 3.0);
    EXPECT_GT(s.humanCaptionShare, 0.0);
    EXPECT_LT(s.humanCaptionShare, 1.0);
    EXPECT_EQ(s.skipped.size(), 3u);
}

TEST(DatasetBuilder, OptionsTurnOffMirroringAndSegmentation) {
    const fs::path root = writeMixedRoot();
    DatasetBuildOptions options = optionsFor(root);
    options.mirror = false;
    options.segment = false;
    options.draftedCaptions = 2;
    const Dataset dataset = DatasetBuilder(options).build().dataset;
    EXPECT_EQ(dataset.clips.size(), 8u);
    for (const Clip& clip : dataset.clips) {
        EXPECT_FALSE(clip.mirrored);
        if (!clip.captions.front().human) {
            EXPECT_EQ(clip.captions.size(), 2u);
        }
    }
    EXPECT_EQ(clipById(dataset, "bandai/dataset-5/data/dataset-5_bow_happy_001").motion.frameCount(), 900);
}

TEST(DatasetBuilder, OutputIsTheSameWithOneOrTwoWorkersAndProgressRunsOnTheCaller) {
    const fs::path root = writeMixedRoot();
    DatasetBuildOptions options = optionsFor(root);
    options.workers = 1;
    const Dataset one = DatasetBuilder(options).build().dataset;
    options.workers = 2;
    std::vector<std::pair<int, int>> calls;
    const auto caller = std::this_thread::get_id();
    bool onCaller = true;
    const Dataset two = DatasetBuilder(options).build([&](int done, int total) {
                                                    calls.emplace_back(done, total);
                                                    onCaller = onCaller && std::this_thread::get_id() == caller;
                                                }).dataset;
    test::expectSameDataset(one, two);
    EXPECT_TRUE(onCaller);
    ASSERT_FALSE(calls.empty());
    EXPECT_EQ(calls.back(), std::make_pair(10, 10));   // 10 BVH files found
    for (size_t i = 1; i < calls.size(); ++i) EXPECT_GT(calls[i].first, calls[i - 1].first);
}

TEST(DatasetBuilder, ThrowingFromProgressCancels) {
    const fs::path root = writeMixedRoot();
    EXPECT_THROW(DatasetBuilder(optionsFor(root)).build([](int done, int) {
        if (done >= 1) throw std::runtime_error("cancelled");
    }),
                 std::runtime_error);
}

TEST(DatasetBuilder, TakesOnAnotherSkeletonAreSkipped) {
    const fs::path root = test::scratchDir();
    test::writePlainTake(root / "a", "walk", test::fixtureMotion(40), std::vector<std::string>{"A walk."});
    const test::SyntheticCharacter cmu = test::cmuLikeCharacter();
    test::writePlainTake(root / "b", "cmu", test::walkingMotion(cmu, 40, 30.0f), std::vector<std::string>{"A walk."});
    const Dataset dataset = DatasetBuilder(optionsFor(root)).build().dataset;
    EXPECT_EQ(dataset.takes, 1);
    const std::string reason = reasonFor(dataset, "b/cmu.bvh");
    EXPECT_NE(reason.find("skeleton differs from a/walk.bvh: 25 joints instead of 21"), std::string::npos) << reason;
}

TEST(DatasetBuilder, CacheIsReusedAndRebuiltWhenStaleOrCorrupt) {
    const fs::path root = writeMixedRoot();
    const fs::path cache = root.parent_path() / "cache";   // scratchDir() again would empty the folder
    const DatasetBuilder builder(optionsFor(root, cache));

    const LoadedDataset first = builder.load();
    EXPECT_EQ(first.origin, DatasetOrigin::Built);
    EXPECT_EQ(first.note, "no cache yet");
    ASSERT_TRUE(fs::exists(builder.cacheFile()));
    const nlohmann::json summary = nlohmann::json::parse(readFileBytes(builder.summaryFile()));
    EXPECT_EQ(summary.at("clips").get<int>(), first.summary.clips);
    EXPECT_EQ(summary.at("splits").at("train").at("clips").get<int>(), first.summary.splits[0].clips);
    EXPECT_EQ(summary.at("skipped").size(), 3u);
    EXPECT_EQ(summary.at("cache_version").get<uint32_t>(), kDatasetCacheVersion);

    const LoadedDataset second = builder.load();
    EXPECT_EQ(second.origin, DatasetOrigin::Cache);
    EXPECT_EQ(second.note, "");
    test::expectSameDataset(first.dataset, second.dataset);
    EXPECT_EQ(second.summary.clips, first.summary.clips);

    // An edited caption file (new size and time) makes the cache stale.
    const fs::path captions = root / "plain" / "studio" / "jump.txt";
    test::writeText(captions, "A person leaps high.\n");
    fs::last_write_time(captions, fs::last_write_time(captions) + std::chrono::seconds(5));
    const LoadedDataset edited = builder.load();
    EXPECT_EQ(edited.origin, DatasetOrigin::Built);
    EXPECT_NE(edited.note.find("changed"), std::string::npos) << edited.note;
    EXPECT_EQ(clipById(edited.dataset, "plain/studio/jump").captions.at(0).text, "A person leaps high.");
    EXPECT_EQ(builder.load().origin, DatasetOrigin::Cache);

    // An added file, and other options, too.
    test::writePlainTake(root / "plain" / "studio", "extra", test::fixtureMotion(40), std::vector<std::string>{"More."});
    EXPECT_EQ(builder.load().origin, DatasetOrigin::Built);
    DatasetBuildOptions reseeded = builder.options();
    reseeded.seed = 2;
    EXPECT_EQ(DatasetBuilder(reseeded).load().origin, DatasetOrigin::Built);
    EXPECT_EQ(builder.load().origin, DatasetOrigin::Built);   // the cache now holds the seed-2 build

    // A truncated cache is rebuilt with a note that says why.
    const std::string bytes = readFileBytes(builder.cacheFile());
    writeFileAtomically(builder.cacheFile(), std::string_view(bytes).substr(0, bytes.size() / 2));
    const LoadedDataset repaired = builder.load();
    EXPECT_EQ(repaired.origin, DatasetOrigin::Built);
    EXPECT_NE(repaired.note.find("unreadable cache rebuilt"), std::string::npos) << repaired.note;
    EXPECT_NE(repaired.note.find("truncated"), std::string::npos) << repaired.note;
    EXPECT_EQ(builder.load().origin, DatasetOrigin::Cache);
}

// Issue 16, item 6: a build that fails leaves no cache folder (nor a partial one) behind, and the
// corrected rerun into the same folder builds it.
TEST(DatasetBuilder, AFailedBuildLeavesNoFolderAndTheRerunBuildsIt) {
    const fs::path scratch = test::scratchDir(), root = scratch / "takes", cache = scratch / "dataset";
    test::writeText(root / "walk.bvh", "HIERARCHY\nROOT Hips\n{\n");   // malformed: skipped, and nothing else
    test::writeText(root / "walk.txt", "A person walks.\n");
    const auto onlyTheTakes = [&] {
        std::vector<std::string> names;
        for (const fs::directory_entry& entry : fs::directory_iterator(scratch)) names.push_back(entry.path().filename().string());
        EXPECT_EQ(names, std::vector<std::string>{"takes"}) << "no cache folder, no partial folder";
    };
    const std::string message = test::errorOf([&] { DatasetBuilder(optionsFor(root, cache)).load(); });
    EXPECT_NE(message.find(root.string() + ": no clip to write to " + cache.string() + " (1 takes found, 1 files skipped): walk.bvh: "),
              std::string::npos)
        << message;
    onlyTheTakes();
    test::writePlainTake(root, "jump", test::fixtureMotion(45), std::vector<std::string>{"A person jumps."});
    EXPECT_THROW(DatasetBuilder(optionsFor(root, cache)).build([](int, int) { throw std::runtime_error("cancelled"); }),
                 std::runtime_error);
    onlyTheTakes();

    const LoadedDataset built = DatasetBuilder(optionsFor(root, cache)).load();
    EXPECT_EQ(built.dataset.takes, 1);
    EXPECT_TRUE(fs::is_regular_file(cache / "dataset.bin"));
    EXPECT_TRUE(fs::is_regular_file(cache / "dataset.json"));
    EXPECT_EQ(std::distance(fs::directory_iterator(scratch), fs::directory_iterator()), 2) << "takes/ and dataset/";
    EXPECT_EQ(DatasetBuilder(optionsFor(root, cache)).load().origin, DatasetOrigin::Cache) << "an existing cache folder is reused";
}

TEST(DatasetBuilder, BandaiDataset1) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const fs::path root = mocap / "bandai-namco" / "dataset-1";
    const fs::path cache = test::scratchDir() / "cache";
    const DatasetBuilder builder(optionsFor(root, cache));
    const auto start = std::chrono::steady_clock::now();
    const LoadedDataset built = builder.build();
    const double buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto loadStart = std::chrono::steady_clock::now();
    const LoadedDataset loaded = builder.load();
    const double loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - loadStart).count();
    std::cout << "[ timing   ] dataset-1: built in " << buildSeconds << " s, loaded from cache in " << loadSeconds << " s\n"
              << toJson(built.summary).dump(2) << "\n";

    // 17 contents are listed; the only take of dance-long is missing from the data (its json is
    // there), so the clips cover 16 of them.
    EXPECT_EQ(BandaiLabels::load(root / "cfg").contents().size(), 17u);
    const DatasetSummary& s = built.summary;
    EXPECT_EQ(s.takes, 174);
    EXPECT_EQ(s.contents, 16);
    EXPECT_EQ(s.mirrored, s.originals);
    EXPECT_GE(s.originals, 174);
    EXPECT_GT(s.segmentedTakes, 0);
    EXPECT_NEAR(s.originalHours, 31914 / 30.0 / 3600.0, 1e-3);
    ASSERT_EQ(s.skipped.size(), 1u);
    EXPECT_EQ(s.skipped[0].path, "data/dataset-1_dance-long_normal_001.json");
    std::set<std::string> trainContents;
    for (const Clip& clip : built.dataset.clips) {
        if (clip.split == Split::Train && !clip.mirrored) trainContents.insert(clip.labels->content);
        EXPECT_EQ(clip.endFrame - clip.firstFrame, clip.motion.frameCount()) << clip.id;
        if (clip.id.find('#') != std::string::npos && !clip.mirrored) {
            EXPECT_LE(clip.motion.durationSeconds(), 12.0f) << clip.id;
        }
    }
    EXPECT_EQ(trainContents.size(), 16u);
    EXPECT_FALSE(trainContents.count("dance-long"));
    EXPECT_GT(s.splits[static_cast<int>(Split::Test)].clips, 0);
    EXPECT_EQ(loaded.origin, DatasetOrigin::Cache);
    test::expectSameDataset(built.dataset, loaded.dataset);
}

}  // namespace
}  // namespace momask::data
