#pragma once
// The benchmark's reference row: the real test crops themselves.
#include "engine/benchmark/MotionSource.h"

namespace momask::benchmark {

class RealSource : public MotionSource {
public:
    std::string name() const override { return "Real motions"; }
    std::string kind() const override { return "real"; }
    MotionSet motionsFor(const TestBatch& batch, uint64_t) override { return batch.real; }
};

}  // namespace momask::benchmark
