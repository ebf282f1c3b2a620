#include "engine/benchmark/Benchmark.h"

#include <gtest/gtest.h>

#include "GeneratorTestModel.h"
#include "TestData.h"
#include "TinyEvaluator.h"
#include "TextTestCorpus.h"
#include "TrainerTestData.h"
#include "engine/benchmark/GeneratedSource.h"
#include "engine/benchmark/RealSource.h"
#include "engine/benchmark/ReconstructionSource.h"
#include "engine/benchmark/RetrievalSource.h"
#include "engine/model/MotionModel.h"

namespace momask::benchmark {
namespace {

struct Fixture {
    test::TrainerData t = test::trainerData();
    EvaluatorSpace space;

    Fixture()
        : space([] {
              torch::manual_seed(11);
              return model::MotionTextEvaluator(test::tinyEvaluator(),
                                                model::TextTokenizer::load(test::trainTestTokenizer(test::scratchDir()), 24));
          }(),
                t.data.stats, *t.codec) {}
};

BenchmarkOptions tinyOptions() {
    BenchmarkOptions o;
    o.repeats = 3;
    o.pool = 2;
    o.minFrames = 16;
    o.maxFrames = 64;
    o.diversityPairs = 4;
    o.mmTexts = 2;
    o.mmGenerations = 3;
    o.mmPairs = 3;
    o.console = nullptr;
    return o;
}

TEST(Benchmark, RealRowIsItsOwnReferenceAndRunsAreRepeatable) {
    Fixture f;
    RealSource real;
    RetrievalSource retrieval(f.space, f.t.data.train);
    const BenchmarkReport a = runBenchmark(f.space, f.t.data.train, {&real, &retrieval}, tinyOptions());
    EXPECT_EQ(a.testClips, 5);          // 4 clips of 64 frames and one of 20 (a 16-frame crop)
    EXPECT_EQ(a.samplesPerRepeat, 4);   // two whole pools of 2
    ASSERT_EQ(a.rows.size(), 2u);
    EXPECT_EQ(a.rows[0].kind, "real");
    EXPECT_NEAR(a.rows[0].metrics.at("fid").mean, 0.0, 1e-4);
    for (const char* key : {"top1", "top2", "top3", "matching", "mm_distance", "fid", "diversity"})
        EXPECT_EQ(a.rows[1].metrics.at(key).repeats, 3) << key;
    EXPECT_EQ(a.rows[1].metrics.count("multimodality"), 0u);   // retrieval gives one motion per text
    EXPECT_DOUBLE_EQ(a.rows[0].metrics.at("top2").mean, 1.0);  // a pool of 2: everything is in the top 2
    EXPECT_EQ(a.sanity.count("shuffled_top1"), 1u);
    EXPECT_EQ(a.sanity.count("real_vs_real_fid"), 1u);

    const BenchmarkReport b = runBenchmark(f.space, f.t.data.train, {&real, &retrieval}, tinyOptions());
    nlohmann::json ja = a.toJson(), jb = b.toJson();
    for (nlohmann::json* j : {&ja, &jb}) {
        j->erase("seconds");
        for (nlohmann::json& row : (*j)["rows"]) row.erase("seconds");
    }
    EXPECT_EQ(ja, jb);
}

TEST(RetrievalSource, FindsTheClipOfAnExactTrainingCaption) {
    Fixture f;
    RetrievalSource retrieval(f.space, f.t.data.train);
    std::vector<std::string> captions;
    for (const train::FeatureClip& clip : f.t.data.train.clips) captions.push_back(clip.captions.back());
    const std::vector<int> nearest = retrieval.nearestClips(captions);
    for (size_t i = 0; i < nearest.size(); ++i) EXPECT_EQ(nearest[i], static_cast<int>(i)) << captions[i];
}

TEST(Benchmark, GeneratedAndReconstructedRowsKeepTheCropLengths) {
    Fixture f;
    auto model = std::make_shared<model::MotionModel>(model::MotionModel::load(test::writeTinyModel(test::scratchDir())));
    generate::DecodeOptions decoding;
    decoding.steps = 2;
    GeneratedSource generated("tiny", model, decoding, f.space);
    ReconstructionSource reconstructed("tiny tokenizer", model->tokenizer(), model->stats(), f.space);
    const std::vector<std::string> captions = {"a person walks.", "someone waves."};
    const MotionSet variations = generated.variationsFor(captions, {32, 48}, 3, 5);
    EXPECT_EQ(variations.lengths.size(0), 6);
    EXPECT_EQ(variations.lengths[0].item<int64_t>(), 32);
    EXPECT_EQ(variations.lengths[5].item<int64_t>(), 48);
    EXPECT_TRUE(torch::equal(generated.variationsFor(captions, {32, 48}, 3, 5).features, variations.features));

    const BenchmarkReport r = runBenchmark(f.space, f.t.data.train, {&generated, &reconstructed}, tinyOptions());
    EXPECT_EQ(r.rows[0].metrics.at("multimodality").repeats, 3);
    EXPECT_EQ(r.rows[1].metrics.count("multimodality"), 0u);
    EXPECT_TRUE(std::isfinite(r.rows[0].metrics.at("fid").mean));
}

}  // namespace
}  // namespace momask::benchmark
