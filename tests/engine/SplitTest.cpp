#include <map>
#include <set>

#include <gtest/gtest.h>

#include "engine/data/Split.h"
#include "engine/data/StableHash.h"

namespace momask::data {
namespace {

Clip clipOf(const std::string& dataset, const std::string& content, const std::string& style, bool mirrored = false) {
    Clip clip;
    clip.dataset = dataset;
    clip.labels = ClipLabels{content, style};
    clip.scenario = scenarioName(dataset, clip.labels);
    clip.mirrored = mirrored;
    clip.id = clip.scenario + (mirrored ? "#mirror" : "");
    return clip;
}

// The first "<prefix><N>" (N = 0, 1, ...) that the rule sends to `split`.
std::string nameWithSplit(const std::string& prefix, Split split) {
    for (int n = 0;; ++n)
        if (const std::string name = prefix + std::to_string(n); scenarioSplit(name) == split) return name;
}

TEST(Split, HashIsFnv1aAndStable) {
    // Published FNV-1a 64 test vectors.
    EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
    // The split of a scenario is part of the dataset's definition: it must never drift.
    EXPECT_EQ(scenarioHash("dataset-2/walk/elderly"), unitInterval(mix64(fnv1a64("dataset-2/walk/elderly"))));
    EXPECT_EQ(scenarioName("dataset-2", ClipLabels{"walk", "elderly"}), "dataset-2/walk/elderly");
    EXPECT_EQ(scenarioName("my-takes", std::nullopt), "my-takes");
}

TEST(Split, RuleHoldsOutAboutTenAndFivePercent) {
    std::map<Split, int> count;
    const int n = 20000;
    for (int i = 0; i < n; ++i) ++count[scenarioSplit("dataset-x/content" + std::to_string(i % 97) + "/style" + std::to_string(i))];
    EXPECT_NEAR(count[Split::Test] / double(n), 0.10, 0.01);
    EXPECT_NEAR(count[Split::Val] / double(n), 0.05, 0.01);
    EXPECT_EQ(scenarioSplit("anything", {0.0, 0.0}), Split::Train);
}

TEST(Split, WholeScenariosHeldOutAndMirrorsFollowTheirOriginal) {
    std::vector<Clip> clips;
    for (int c = 0; c < 10; ++c)
        for (int s = 0; s < 12; ++s)
            for (int take = 0; take < 3; ++take) {
                clips.push_back(clipOf("ds", "c" + std::to_string(c), "s" + std::to_string(s)));
                clips.push_back(clipOf("ds", "c" + std::to_string(c), "s" + std::to_string(s), true));
                clips.back().labels->content = "mirrored-label";   // a mirrored label must not matter
            }
    assignSplits(clips);
    std::map<std::string, std::set<Split>> splitsOf;
    std::map<std::string, std::set<Split>> contentSplits;
    for (const Clip& clip : clips) {
        splitsOf[clip.scenario].insert(clip.split);
        if (!clip.mirrored) contentSplits[clip.labels->content].insert(clip.split);
    }
    std::set<Split> used;
    for (const auto& [scenario, splits] : splitsOf) {
        EXPECT_EQ(splits.size(), 1u) << scenario;
        used.insert(*splits.begin());
    }
    EXPECT_EQ(used.size(), 3u);
    for (const auto& [content, splits] : contentSplits) EXPECT_TRUE(splits.count(Split::Train)) << content;
}

TEST(Split, EveryContentKeepsATrainingScenario) {
    const std::string prefix = "ds/kick/";
    const std::string held = nameWithSplit(prefix + "s", Split::Test).substr(prefix.size());
    std::vector<Clip> clips{clipOf("ds", "kick", held), clipOf("ds", "kick", held, true)};
    assignSplits(clips);
    EXPECT_EQ(clips[0].split, Split::Train);   // the content's only scenario
    EXPECT_EQ(clips[1].split, Split::Train);

    // Two held-out scenarios of one content: the one with the larger hash (val > test) trains.
    const std::string other = nameWithSplit(prefix + "t", Split::Val).substr(prefix.size());
    clips = {clipOf("ds", "kick", held), clipOf("ds", "kick", other)};
    assignSplits(clips);
    EXPECT_EQ(clips[0].split, Split::Test);
    EXPECT_EQ(clips[1].split, Split::Train);
}

TEST(Split, AddingFilesDoesNotMoveExistingScenarios) {
    std::vector<Clip> before;
    for (int c = 0; c < 5; ++c)
        for (int s = 0; s < 10; ++s) before.push_back(clipOf("ds", "c" + std::to_string(c), "s" + std::to_string(s)));
    std::vector<Clip> after = before;
    for (int c = 0; c < 5; ++c) after.push_back(clipOf("ds", "c" + std::to_string(c), "s" + std::to_string(99)));
    for (int s = 0; s < 10; ++s) after.push_back(clipOf("other", "new", "s" + std::to_string(s)));
    assignSplits(before);
    assignSplits(after);
    for (size_t i = 0; i < before.size(); ++i) EXPECT_EQ(before[i].split, after[i].split) << before[i].scenario;
}

TEST(Split, UnlabelledClipsSplitByFolderWithOneFolderTraining) {
    std::vector<Clip> clips;
    for (const Split split : {Split::Test, Split::Val, Split::Test}) {
        Clip clip;
        clip.dataset = nameWithSplit(split == Split::Val ? "folder" : "takes-" + std::to_string(clips.size()) + "-", split);
        clip.scenario = scenarioName(clip.dataset, std::nullopt);
        clips.push_back(clip);
    }
    assignSplits(clips);
    int train = 0;
    for (const Clip& clip : clips) train += clip.split == Split::Train;
    EXPECT_EQ(train, 1);   // all unlabelled clips form one content group
    EXPECT_EQ(clips[1].split, Split::Train);   // the val folder has the largest hash
}

TEST(Split, ByTakeHoldsOutWholeTakesWithTheirSegmentsAndMirrors) {
    std::vector<Clip> clips;
    for (const std::string take : {"a.bvh", "b.bvh", "c.bvh", "d.bvh", "e.bvh"})
        for (bool mirrored : {false, true}) {
            Clip clip;
            clip.source = take;
            clip.mirrored = mirrored;
            clips.push_back(clip);
            clips.push_back(clip);   // a second segment
        }
    splitByTake(clips, 0.2);
    std::set<std::string> val, train;
    for (const Clip& c : clips) (c.split == Split::Val ? val : train).insert(c.source);
    ASSERT_EQ(val.size(), 1u) << "round(0.2 * 5) takes";
    EXPECT_EQ(train.size(), 4u) << "no take is in both splits";
    std::string lowest = "a.bvh";
    for (const std::string take : {"b.bvh", "c.bvh", "d.bvh", "e.bvh"})
        if (scenarioHash(take) < scenarioHash(lowest)) lowest = take;
    EXPECT_EQ(*val.begin(), lowest);

    std::vector<Clip> two(clips.begin(), clips.begin() + 8);   // takes a and b
    splitByTake(two, 0.9);
    int held = 0;
    for (const Clip& c : two) held += c.split == Split::Val;
    EXPECT_EQ(held, 4) << "one take always trains";

    for (Clip& c : two) c.motion = motion::Motion(motion::Skeleton(), c.source == "a.bvh" ? 10 : 100, 30.0f);
    splitByTake(two, 0.5, 64);
    for (const Clip& c : two) EXPECT_EQ(c.split, c.source == "b.bvh" ? Split::Val : Split::Train) << "a is too short to measure";

    std::vector<Clip> one(clips.begin(), clips.begin() + 4);
    try {
        splitByTake(one, 0.2);
        ADD_FAILURE() << "one take cannot be split";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("1 take(s): at least 2"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace momask::data
