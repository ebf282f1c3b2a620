#include "engine/benchmark/MotionSource.h"

#include "engine/util/Error.h"

namespace momask::benchmark {

MotionSet MotionSource::variationsFor(const std::vector<std::string>&, const std::vector<int>&, int, uint64_t) {
    throw Error(name() + ": gives one motion per text (no multimodality)");
}

}  // namespace momask::benchmark
