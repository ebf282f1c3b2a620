#pragma once
// What a built dataset holds, in numbers (also written as `dataset.json` beside the cache).
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/data/Dataset.h"

namespace momask::data {

struct SplitSize {
    int clips = 0;        // originals and mirrored copies
    double hours = 0.0;
};

struct DatasetSummary {
    int takes = 0;              // source BVH files that gave clips
    int segmentedTakes = 0;     // of those, takes cut into more than one clip
    int clips = 0;              // originals + mirrored
    int originals = 0;
    int mirrored = 0;
    int contents = 0;           // distinct (dataset, content label) among originals
    int scenarios = 0;          // distinct split scenarios
    double hours = 0.0;         // all clips
    double originalHours = 0.0;
    double captionsPerClip = 0.0;
    double humanCaptionShare = 0.0;   // fraction of captions written by people
    double wordsPerCaption = 0.0;     // mean, CaptionText.h wordCount
    std::array<SplitSize, kSplitCount> splits{};   // indexed by Split
    std::vector<SkippedFile> skipped;
};

DatasetSummary summarize(const Dataset& dataset);
nlohmann::json toJson(const DatasetSummary& summary);

}  // namespace momask::data
