#include "engine/benchmark/Benchmark.h"

#include <algorithm>
#include <chrono>

#include "engine/benchmark/EmbeddingMetrics.h"
#include "engine/train/MotionBatcher.h"
#include "engine/util/Error.h"
#include "engine/util/SecondsSince.h"

namespace momask::benchmark {

namespace {

using Clock = std::chrono::steady_clock;

uint64_t mix(uint64_t seed, uint64_t a, uint64_t b = 0) {
    uint64_t x = seed ^ (a * 0x9E3779B97F4A7C15ull) ^ (b * 0xC2B2AE3D27D4EB4Full);
    x ^= x >> 31;
    x *= 0xBF58476D1CE4E5B9ull;
    return x ^ (x >> 29);
}

// The pools of repeat `draw`: whole pools of `pool` samples from a MotionBatcher seeded by the draw.
std::vector<TestBatch> drawBatches(const train::FeatureClips& test, const BenchmarkOptions& o, int pool, uint64_t draw) {
    train::BatcherOptions b;
    b.maxFrames = o.maxFrames;
    b.frameUnit = o.frameUnit;
    b.minFrames = o.minFrames;
    b.seed = mix(o.seed, draw);
    const train::MotionBatcher batcher(test, b, "test");
    std::vector<TestBatch> batches;
    for (int64_t p = 0; p < batcher.clipCount() / pool; ++p) {
        train::MotionBatch batch = batcher.batch(p, pool);
        batches.push_back({{batch.features, batch.lengths}, batch.captions});
    }
    return batches;
}

Embeddings embedAll(EvaluatorSpace& space, const std::vector<MotionSet>& sets) {
    std::vector<torch::Tensor> h0, mean;
    for (const MotionSet& set : sets) {
        const Embeddings e = space.embedMotions(set);
        h0.push_back(e.h0);
        mean.push_back(e.mean);
    }
    return {torch::cat(h0), torch::cat(mean)};
}

// Text latents shuffled inside each pool (one random permutation per pool).
torch::Tensor shuffledInPools(const torch::Tensor& text, int pool, uint64_t seed) {
    torch::Generator generator = at::detail::createCPUGenerator(seed);
    std::vector<torch::Tensor> parts;
    for (int64_t start = 0; start + pool <= text.size(0); start += pool)
        parts.push_back(text.narrow(0, start, pool).index_select(0, torch::randperm(pool, generator)));
    return torch::cat(parts);
}

void addScores(std::map<std::string, std::vector<double>>& values, const RetrievalScores& s, const std::string& prefix = "") {
    values[prefix + "top1"].push_back(s.topK[0]);
    values[prefix + "top2"].push_back(s.topK[1]);
    values[prefix + "top3"].push_back(s.topK[2]);
    if (!prefix.empty()) return;
    values["matching"].push_back(s.matchingScore);
    values["mm_distance"].push_back(s.mmDistance);
}

std::map<std::string, MeanInterval> summarise(const std::map<std::string, std::vector<double>>& values) {
    std::map<std::string, MeanInterval> out;
    for (const auto& [key, list] : values) out[key] = meanInterval(list);
    return out;
}

}  // namespace

nlohmann::json BenchmarkOptions::toJson() const {
    return {{"repeats", repeats},   {"pool", pool},   {"min_frames", minFrames},
            {"max_frames", maxFrames}, {"frame_unit", frameUnit}, {"diversity_pairs", diversityPairs},
            {"mm_texts", mmTexts},  {"mm_generations", mmGenerations}, {"mm_pairs", mmPairs},
            {"seed", seed}};
}

nlohmann::json BenchmarkReport::toJson() const {
    nlohmann::json rowsJson = nlohmann::json::array();
    for (const RowResult& row : rows) {
        nlohmann::json metrics = nlohmann::json::object();
        for (const auto& [key, value] : row.metrics) metrics[key] = value.toJson();
        rowsJson.push_back({{"name", row.name}, {"kind", row.kind}, {"metrics", metrics}, {"seconds", row.seconds}});
    }
    nlohmann::json sanityJson = nlohmann::json::object();
    for (const auto& [key, value] : sanity) sanityJson[key] = value.toJson();
    return {{"options", options.toJson()}, {"samples_per_repeat", samplesPerRepeat}, {"test_clips", testClips},
            {"pool", pool}, {"rows", rowsJson}, {"sanity", sanityJson}, {"seconds", seconds}};
}

BenchmarkReport runBenchmark(EvaluatorSpace& space, const train::FeatureClips& test, const std::vector<MotionSource*>& rows,
                             const BenchmarkOptions& options) {
    if (options.repeats < 1) throw Error("benchmark: repeats must be >= 1");
    const auto start = Clock::now();
    BenchmarkReport report;
    report.options = options;
    {
        train::BatcherOptions b;
        b.maxFrames = options.maxFrames;
        b.frameUnit = options.frameUnit;
        b.minFrames = options.minFrames;
        report.testClips = static_cast<int>(train::MotionBatcher(test, b, "test").clipCount());
    }
    report.pool = std::min(options.pool, report.testClips);
    if (report.pool < 2) throw Error("benchmark: the test split has " + std::to_string(report.testClips) + " usable clips, too few for a pool");

    std::vector<std::map<std::string, std::vector<double>>> values(rows.size());
    std::vector<double> rowSeconds(rows.size(), 0.0);
    std::map<std::string, std::vector<double>> sanity;
    for (int r = 0; r < options.repeats; ++r) {
        const std::vector<TestBatch> batches = drawBatches(test, options, report.pool, static_cast<uint64_t>(r));
        std::vector<std::string> captions;
        std::vector<MotionSet> real;
        for (const TestBatch& b : batches) {
            captions.insert(captions.end(), b.captions.begin(), b.captions.end());
            real.push_back(b.real);
        }
        report.samplesPerRepeat = static_cast<int>(captions.size());
        const Embeddings text = space.embedTexts(captions);
        const Embeddings realEmbedded = embedAll(space, real);

        addScores(sanity, retrievalScores(shuffledInPools(text.mean, report.pool, mix(options.seed, r, 1)), realEmbedded.mean,
                                          report.pool), "shuffled_");
        std::vector<MotionSet> otherDraw;
        for (const TestBatch& b : drawBatches(test, options, report.pool, static_cast<uint64_t>(r + options.repeats)))
            otherDraw.push_back(b.real);
        sanity["real_vs_real_fid"].push_back(frechetDistance(realEmbedded.h0, embedAll(space, otherDraw).h0));

        for (size_t row = 0; row < rows.size(); ++row) {
            MotionSource& source = *rows[row];
            const auto rowStart = Clock::now();
            std::vector<MotionSet> motions;
            try {
                for (size_t p = 0; p < batches.size(); ++p) motions.push_back(source.motionsFor(batches[p], mix(options.seed, r, p + 2)));
            } catch (const Error& e) {
                throw Error(source.name() + ": " + e.what());
            }
            const Embeddings embedded = embedAll(space, motions);
            std::map<std::string, std::vector<double>>& v = values[row];
            addScores(v, retrievalScores(text.mean, embedded.mean, report.pool));
            v["fid"].push_back(frechetDistance(realEmbedded.h0, embedded.h0));
            const int n = static_cast<int>(embedded.h0.size(0));
            v["diversity"].push_back(diversity(embedded.h0, std::min(options.diversityPairs, n), mix(options.seed, r, 3)));
            if (source.sampling() && options.mmTexts > 0 && options.mmGenerations > 1) {
                const int texts = std::min(options.mmTexts, n);
                std::vector<int> frames;
                for (int i = 0; i < texts; ++i) frames.push_back(static_cast<int>(batches[0].real.lengths[i].item<int64_t>()));
                const std::vector<std::string> mmCaptions(captions.begin(), captions.begin() + texts);
                const Embeddings variations =
                    space.embedMotions(source.variationsFor(mmCaptions, frames, options.mmGenerations, mix(options.seed, r, 4)));
                v["multimodality"].push_back(multimodality(variations.h0.view({texts, options.mmGenerations, -1}),
                                                           std::min(options.mmPairs, options.mmGenerations), mix(options.seed, r, 5)));
            }
            rowSeconds[row] += secondsSince(rowStart);
            if (options.console)
                std::fprintf(options.console, "repeat %d/%d  %-32s top1 %.3f  fid %.3f  (%.1f s)\n", r + 1, options.repeats,
                             source.name().c_str(), v["top1"].back(), v["fid"].back(), secondsSince(rowStart));
        }
    }
    for (size_t row = 0; row < rows.size(); ++row)
        report.rows.push_back({rows[row]->name(), rows[row]->kind(), summarise(values[row]), rowSeconds[row]});
    report.sanity = summarise(sanity);
    report.seconds = secondsSince(start);
    return report;
}

}  // namespace momask::benchmark
