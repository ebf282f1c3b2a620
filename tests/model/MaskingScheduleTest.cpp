#include <gtest/gtest.h>

#include <cmath>

#include "engine/model/MaskingSchedule.h"
#include "engine/util/Error.h"

using namespace momask::model;

TEST(MaskingSchedule, RatioIsCosineFromOneToZero) {
    EXPECT_DOUBLE_EQ(maskRatio(0.0), 1.0);
    EXPECT_NEAR(maskRatio(1.0), 0.0, 1e-12);
    EXPECT_NEAR(maskRatio(0.5), std::sqrt(0.5), 1e-12);
    for (double t = 0.0; t < 1.0; t += 0.01) EXPECT_GT(maskRatio(t), maskRatio(t + 0.01));
}

TEST(MaskingSchedule, CountIsRoundedAndAtLeastOne) {
    EXPECT_EQ(maskCount(0.0, 120), 120);
    EXPECT_EQ(maskCount(1.0, 120), 1);  // cos(pi/2) * 120 rounds to 0, clamped to 1
    EXPECT_EQ(maskCount(0.99, 10), 1);
    EXPECT_EQ(maskCount(0.5, 100), 71);  // round(70.71)
    EXPECT_EQ(maskCount(0.5, 1), 1);
    EXPECT_EQ(maskCount(0.3, 0), 0);  // nothing to mask
}

TEST(MaskingSchedule, TensorCountsMatchScalarCounts) {
    const torch::Tensor t = torch::linspace(0.0, 1.0, 57, torch::kFloat64);
    const torch::Tensor total = torch::arange(0, 57, torch::kInt64) * 3;
    const torch::Tensor counts = maskCounts(t, total);
    for (int64_t i = 0; i < 57; ++i) {
        EXPECT_EQ(counts[i].item<int64_t>(), maskCount(t[i].item<double>(), total[i].item<int64_t>())) << "i=" << i;
    }
    // A 0-dim time broadcasts over the batch.
    const torch::Tensor same = maskCounts(torch::tensor(0.25, torch::kFloat64), torch::tensor({10, 40}));
    EXPECT_EQ(same[0].item<int64_t>(), maskCount(0.25, 10));
    EXPECT_EQ(same[1].item<int64_t>(), maskCount(0.25, 40));
}

TEST(MaskingSchedule, DecodingTimesIncludeBothEnds) {
    const std::vector<double> times = decodingTimes(5);
    ASSERT_EQ(times.size(), 5u);
    EXPECT_DOUBLE_EQ(times.front(), 0.0);
    EXPECT_DOUBLE_EQ(times[2], 0.5);
    EXPECT_DOUBLE_EQ(times.back(), 1.0);
    EXPECT_EQ(decodingTimes(1), std::vector<double>{0.0});
    EXPECT_THROW(decodingTimes(0), momask::Error);
}

TEST(MaskingSchedule, DecodingCountsFixEveryTokenExactlyOnce) {
    // Step i re-masks k_i tokens; the k_i - k_{i+1} best of them are fixed, the last step fixes k_{L-1} = 1.
    for (int64_t valid : {1, 7, 60, 120}) {
        for (int steps : {1, 2, 10, 16}) {
            const std::vector<double> times = decodingTimes(steps);
            int64_t fixed = 0;
            int64_t previous = valid;
            EXPECT_EQ(maskCount(times[0], valid), valid);
            for (size_t i = 0; i < times.size(); ++i) {
                const int64_t k = maskCount(times[i], valid);
                EXPECT_LE(k, previous);
                EXPECT_GE(k, 1);
                const int64_t next = i + 1 < times.size() ? maskCount(times[i + 1], valid) : 0;
                fixed += k - next;
                previous = k;
            }
            EXPECT_EQ(previous, steps == 1 ? valid : 1);
            EXPECT_EQ(fixed, valid) << "valid " << valid << " steps " << steps;
        }
    }
}
