#pragma once
// Which rows of a step's batch one rank of a data-parallel run trains on (DataParallel.h).
// With B = TrainingOptions::batchSize rows per rank, step s's global batch is the draw of
// ranks * B rows that a one-process run with batch size ranks * B makes for step s; rank r takes
// rows [r B, (r + 1) B) of it. A one-process run is the shard {0, 1}: the whole batch.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/util/Error.h"

namespace momask::train {

struct BatchShard {
    int rank = 0;
    int ranks = 1;
    // The step's seed before the rank is mixed in (TrainingLoop sets it every step): the same on every
    // rank, so a draw over the whole global batch (which of its slots are masked) agrees between the
    // ranks and with a one-process run, whose stepSeed it equals.
    uint64_t batchSeed = 0;

    int globalRows(int perRank) const { return perRank * ranks; }
    int64_t firstRow(int perRank) const { return static_cast<int64_t>(rank) * perRank; }
};

// Rows [first, first + count) of a batch's per-row list (captions, clip indices). Throws
// momask::Error naming `what` unless they lie within its rows and count > 0.
template <typename T>
std::vector<T> shardRows(const std::vector<T>& rows, int64_t first, int64_t count, const char* what) {
    const auto size = static_cast<int64_t>(rows.size());
    if (first < 0 || count <= 0 || first + count > size)
        throw Error(std::string(what) + ": rows [" + std::to_string(first) + ", " + std::to_string(first + count) +
                    ") of a batch of " + std::to_string(size));
    return {rows.begin() + first, rows.begin() + first + count};
}

}  // namespace momask::train
