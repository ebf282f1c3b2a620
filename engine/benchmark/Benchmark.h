#pragma once
// The text-to-motion benchmark of spec §5.3 on a held-out split, for any list of rows
// (MotionSource.h).
//
// Repeat r draws the samples afresh: the test clips with at least minFrames frames, shuffled by
// (seed, r), each with a random caption and a random crop of min(frames, maxFrames) frames rounded
// down to frameUnit (a MotionBatcher, epoch 0); consecutive pools of `pool` samples, the last
// partial pool dropped. Every row gives one motion per sample; the evaluator embeds them and the
// captions, and per repeat:
//   top1..3, matching, mm_distance   inside each pool (EmbeddingMetrics.h), latent means
//   fid                              against the real crops of the same repeat, h0
//   diversity                        diversityPairs random pairs (fewer samples: samples / 3)
//   multimodality                    sampling rows only: the first mmTexts captions of the
//                                    repeat, mmGenerations motions each, mmPairs pairs
// Sanity values per repeat: R-precision of the real crops against captions shuffled inside each
// pool (chance is k / pool) and the FID between the real crops of this repeat and those of an
// independent draw (seed, r + repeats), both in BenchmarkReport::sanity.
// Every number is reported as a MeanInterval over the repeats.
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/benchmark/EvaluatorSpace.h"
#include "engine/benchmark/MeanInterval.h"
#include "engine/benchmark/MotionSource.h"
#include "engine/train/FeatureClips.h"

namespace momask::benchmark {

struct BenchmarkOptions {
    int repeats = 20;
    int pool = 100;             // R-precision pool (spec 100); the whole test set if smaller
    int minFrames = 64;         // shorter test clips are left out
    int maxFrames = 320;
    int frameUnit = 16;         // crop lengths: multiples of every generator's frame unit
    int diversityPairs = 300;
    int mmTexts = 10;           // spec: 100 texts x 30 generations; reduced for 2 CPU cores
    int mmGenerations = 10;
    int mmPairs = 10;
    uint64_t seed = 3407;
    std::FILE* console = stderr;   // one line per row and repeat; nullptr: silent

    nlohmann::json toJson() const;
};

struct RowResult {
    std::string name, kind;
    std::map<std::string, MeanInterval> metrics;   // "top1", "top2", "top3", "matching", "mm_distance",
                                                   // "fid", "diversity", "multimodality" (sampling rows)
    double seconds = 0.0;                          // time spent producing this row's motions
};

struct BenchmarkReport {
    BenchmarkOptions options;
    int samplesPerRepeat = 0;     // whole pools
    int testClips = 0;            // usable test clips
    int pool = 0;                 // the pool actually used
    std::vector<RowResult> rows;
    std::map<std::string, MeanInterval> sanity;   // "shuffled_top1..3", "real_vs_real_fid"
    double seconds = 0.0;

    nlohmann::json toJson() const;
};

// `test` normalised with the evaluator's statistics. Throws momask::Error when no whole pool of
// test samples exists or a row fails (the message names the row).
BenchmarkReport runBenchmark(EvaluatorSpace& space, const train::FeatureClips& test, const std::vector<MotionSource*>& rows,
                             const BenchmarkOptions& options);

}  // namespace momask::benchmark
