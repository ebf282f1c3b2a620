#pragma once
// Which rows of a step's batch one rank of a data-parallel run trains on (DataParallel.h).
// With B = TrainingOptions::batchSize rows per rank, step s's global batch is the draw of
// ranks * B rows that a one-process run with batch size ranks * B makes for step s; rank r takes
// rows [r B, (r + 1) B) of it. A one-process run is the shard {0, 1}: the whole batch.
#include <cstdint>

namespace momask::train {

struct BatchShard {
    int rank = 0;
    int ranks = 1;

    int globalRows(int perRank) const { return perRank * ranks; }
    int64_t firstRow(int perRank) const { return static_cast<int64_t>(rank) * perRank; }
};

}  // namespace momask::train
