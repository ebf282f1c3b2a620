#pragma once
// Finding the takes under a dataset root (recursively; folders whose name starts with '.' are not
// entered). Two layouts, told apart per folder, and both may appear under one root:
//   Bandai Namco: a folder `data/` whose parent also holds `cfg/content_label.txt` and
//     `cfg/style_label.txt`. Each `data/X.bvh` is a take labelled by `data/X.json` (BandaiLabels.h);
//     the dataset name is the parent's folder name ("dataset-1"). A json without its BVH, or a BVH
//     without its json, is reported as skipped.
//   Plain: any other `X.bvh` (extension in any case), with `X.txt` captions and/or `X.json` labels
//     beside it (PlainLayout.h); the dataset name is the BVH's parent folder name. A take with an
//     `X.flagged` file beside it (the annotation panel's flag) is reported as skipped.
// Scanning lists and stats files only; it parses nothing (the cache check runs it on every load).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/data/Dataset.h"

namespace momask::data {

enum class Layout { Plain, BandaiNamco };

struct TakeSource {
    std::filesystem::path bvh;
    std::string relative;                // bvh relative to the root, '/' separators
    std::string dataset;
    Layout layout = Layout::Plain;
    std::filesystem::path captionFile;   // plain: X.txt when present, else empty
    std::filesystem::path labelFile;     // X.json when present, else empty
    std::filesystem::path bandaiCfg;     // Bandai: the cfg folder, else empty
};

// A file the dataset depends on, for cache validation.
struct InputFile {
    std::string relative;
    uintmax_t size = 0;
    int64_t modified = 0;   // last write time, file clock ticks
};

struct DatasetScan {
    std::vector<TakeSource> takes;       // sorted by `relative`
    std::vector<SkippedFile> skipped;    // sorted by path
    std::vector<InputFile> inputs;       // sorted by `relative`
};

// momask::Error when `root` is not a readable folder.
DatasetScan scanDataset(const std::filesystem::path& root);

}  // namespace momask::data
