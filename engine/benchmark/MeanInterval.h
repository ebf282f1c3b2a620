#pragma once
// A metric over repeats: mean and the half-width of its 95 % interval, 1.96 * std / sqrt(n) with
// the population standard deviation (numpy's ddof 0), as the reference reports (spec §5.3).
#include <vector>

#include <nlohmann/json.hpp>

namespace momask::benchmark {

struct MeanInterval {
    double mean = 0.0;
    double interval = 0.0;
    int repeats = 0;

    nlohmann::json toJson() const { return {{"mean", mean}, {"interval", interval}, {"repeats", repeats}}; }
};

// Throws momask::Error for no values.
MeanInterval meanInterval(const std::vector<double>& values);

}  // namespace momask::benchmark
