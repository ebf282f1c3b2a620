#include "engine/benchmark/MeanInterval.h"

#include <cmath>

#include "engine/util/Error.h"

namespace momask::benchmark {

MeanInterval meanInterval(const std::vector<double>& values) {
    if (values.empty()) throw Error("mean interval: no values");
    double sum = 0.0;
    for (double v : values) sum += v;
    const double n = static_cast<double>(values.size());
    const double mean = sum / n;
    double squares = 0.0;
    for (double v : values) squares += (v - mean) * (v - mean);
    return {mean, 1.96 * std::sqrt(squares / n) / std::sqrt(n), static_cast<int>(values.size())};
}

}  // namespace momask::benchmark
