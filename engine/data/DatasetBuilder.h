#pragma once
// Builds a Dataset from a root folder (DatasetScan.h: plain and Bandai Namco layouts), or loads it
// from the binary cache (DatasetCache.h) when the cache is current.
//
// Per take (2 worker threads by default; the output order does not depend on them):
//   1. labels (Bandai json or plain X.json) and human captions (plain X.txt);
//      a take with neither captions nor labels is skipped with the reason;
//   2. readBvh, resampled to kDatasetFps when the file has another rate; a take with fewer than
//      2 frames, or whose joint names/parents differ from the first take's, is skipped;
//   3. takes longer than SegmentOptions::maxSeconds are cut (Segmentation.h), except takes with
//      human captions: those describe the whole take, so it stays one clip;
//   4. clips without human captions get `draftedCaptions` drafted ones (CaptionDrafter.h);
//   5. each clip is followed by its mirrored copy (ClipMirror.h) when `mirror` is set.
// Then splits are assigned by scenario (Split.h). Per-file problems (a broken BVH or json, a
// missing file) become Dataset::skipped entries whose reason is the momask::Error message; a
// broken Bandai cfg label file fails the whole build with a momask::Error.
//
// Cache: `cacheDir`/dataset.bin plus `cacheDir`/dataset.json (the DatasetSummary, the fingerprint
// and the cache version), both written atomically, after every take was read; a new `cacheDir` is
// written in a partial folder beside it and renamed (StagedFolder.h), so a build that fails (a
// broken cfg, a cancel, no clip at all: a momask::Error naming the root and the first skipped
// files) leaves no folder behind. The fingerprint covers the cache version, the
// build options and every input file's path, size and modification time, so a changed, added or
// removed file, other options or a new cache version cause a rebuild. A corrupt or truncated cache
// is rebuilt too; LoadedDataset::note says why.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "engine/data/Dataset.h"
#include "engine/data/DatasetScan.h"
#include "engine/data/DatasetSummary.h"
#include "engine/data/Segmentation.h"
#include "engine/data/Split.h"

namespace momask::data {

struct DatasetBuildOptions {
    std::filesystem::path root;
    std::filesystem::path cacheDir;   // empty: no cache is read or written
    bool mirror = true;
    bool segment = true;
    SegmentOptions segmentation;
    SplitRule split;
    int draftedCaptions = 4;          // captions drafted per clip that has no human captions
    uint64_t seed = 1;                // segmentation cuts and caption wording
    int workers = 2;                  // parsing threads
};

enum class DatasetOrigin { Built, Cache };

struct LoadedDataset {
    Dataset dataset;
    DatasetSummary summary;
    DatasetOrigin origin = DatasetOrigin::Built;
    std::string note;   // why it was built instead of loaded ("no cache yet", "sources changed", ...); empty when loaded
};

class DatasetBuilder {
public:
    // Called on the thread that called build/load, after each parsed take: (takes done, takes in
    // all). Throwing from it cancels the build (the workers stop, the exception propagates).
    using Progress = std::function<void(int done, int total)>;

    explicit DatasetBuilder(DatasetBuildOptions options);

    const DatasetBuildOptions& options() const { return options_; }
    std::filesystem::path cacheFile() const { return options_.cacheDir / "dataset.bin"; }
    std::filesystem::path summaryFile() const { return options_.cacheDir / "dataset.json"; }

    // Always parses the sources; writes the cache when cacheDir is set.
    LoadedDataset build(const Progress& progress = {}) const;
    // The cache when it is current, else build().
    LoadedDataset load(const Progress& progress = {}) const;

    // Of these options and the scanned inputs.
    uint64_t fingerprint(const DatasetScan& scan) const;

private:
    LoadedDataset build(const DatasetScan& scan, const Progress& progress) const;

    DatasetBuildOptions options_;
};

}  // namespace momask::data
