#include "engine/model/MaskingSchedule.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/util/Error.h"

namespace momask::model {

double maskRatio(double t) { return std::cos(M_PI * t / 2.0); }

int64_t maskCount(double t, int64_t total) {
    if (total <= 0) return 0;
    const auto rounded = static_cast<int64_t>(std::nearbyint(maskRatio(t) * static_cast<double>(total)));
    return std::clamp<int64_t>(rounded, 1, total);
}

torch::Tensor maskCounts(const torch::Tensor& t, const torch::Tensor& total) {
    const torch::Tensor totalD = total.to(torch::kFloat64);
    const torch::Tensor ratio = torch::cos(t.to(torch::kFloat64) * (M_PI / 2.0));
    const torch::Tensor rounded = torch::round(ratio * totalD).to(torch::kInt64);
    const torch::Tensor totalL = total.to(torch::kInt64);
    return torch::minimum(torch::clamp_min(rounded, 1), totalL);
}

std::vector<double> decodingTimes(int steps) {
    if (steps < 1) throw Error("decodingTimes: steps must be >= 1, got " + std::to_string(steps));
    std::vector<double> times(static_cast<size_t>(steps), 0.0);
    for (int i = 1; i < steps; ++i) times[static_cast<size_t>(i)] = static_cast<double>(i) / (steps - 1);
    return times;
}

}  // namespace momask::model
