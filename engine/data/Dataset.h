#pragma once
// A built dataset: its clips in a deterministic order (takes sorted by path; within a take its
// segments in time order, each original followed by its mirrored copy) and the files that gave no
// clip, with the reason.
#include <string>
#include <vector>

#include "engine/data/Clip.h"

namespace momask::data {

struct SkippedFile {
    std::string path;     // relative to the dataset root, '/' separators
    std::string reason;   // a full sentence, e.g. the momask::Error message naming file and field
};

struct Dataset {
    std::vector<Clip> clips;
    std::vector<SkippedFile> skipped;
    int takes = 0;   // source BVH files that gave at least one clip

    // Indices into `clips` of the clips in `split`, in dataset order.
    std::vector<size_t> indicesOf(Split split) const;
};

}  // namespace momask::data
