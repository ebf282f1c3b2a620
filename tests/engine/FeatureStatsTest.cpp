#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "SyntheticMotion.h"
#include "TestData.h"
#include "engine/features/FeatureStats.h"
#include "engine/util/Error.h"
#include "engine/util/SafeTensors.h"

using namespace momask;
using namespace momask::features;

namespace {

// Rows for a 2-joint layout (D = 32) with dim d of row t = values(t, d).
template <typename F>
FeatureRows makeRows(int frames, F values) {
    FeatureRows rows{FeatureLayout{2}, frames, {}};
    rows.values.resize(static_cast<size_t>(frames) * rows.layout.dim());
    for (int t = 0; t < frames; ++t)
        for (int d = 0; d < rows.layout.dim(); ++d) rows.row(t)[d] = values(t, d);
    return rows;
}

void expectErrorMentions(const std::function<void()>& f, const std::string& needle) {
    try {
        f();
        ADD_FAILURE() << "expected an error mentioning '" << needle << "'";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

}  // namespace

TEST(FeatureStats, MeanAndPopulationStdOverAllClips) {
    // Dim 0 takes 1, 2, 3 (clip a) and 4, 5 (clip b): mean 3, population std sqrt(2).
    const FeatureRows a = makeRows(3, [](int t, int d) { return d == 0 ? t + 1.0f : 0.5f * d; });
    const FeatureRows b = makeRows(2, [](int t, int d) { return d == 0 ? t + 4.0f : 0.5f * d; });
    const FeatureStats s = FeatureStats::compute({a, b});
    EXPECT_EQ(s.frames(), 5);
    EXPECT_EQ(s.layout().joints, 2);
    ASSERT_EQ(s.mean().size(), 32u);
    EXPECT_NEAR(s.mean()[0], 3.0f, 1e-6f);
    EXPECT_NEAR(s.stddev()[0], std::sqrt(2.0f), 1e-6f);
    // Constant dims keep their mean and get std 1 (only centred).
    EXPECT_NEAR(s.mean()[7], 3.5f, 1e-6f);
    EXPECT_EQ(s.stddev()[7], 1.0f);
}

TEST(FeatureStats, DoubleAccumulationKeepsSmallSpreadsOnLargeOffsets) {
    // 2e4 rows of 1000 + 0.01 * (+-1): float sums would lose the spread entirely.
    const FeatureRows rows = makeRows(20000, [](int t, int) { return 1000.0f + ((t % 2) ? 0.01f : -0.01f); });
    const FeatureStats s = FeatureStats::compute({rows});
    EXPECT_NEAR(s.mean()[3], 1000.0f, 1e-3f);
    EXPECT_NEAR(s.stddev()[3], 0.01f, 1e-4f);
}

TEST(FeatureStats, StdFloorAppliesBelowTheThreshold) {
    const float tiny = FeatureStats::kMinStd / 4, small = FeatureStats::kMinStd * 4;
    const FeatureRows rows = makeRows(4, [&](int t, int d) { return (t % 2 ? 1.0f : -1.0f) * (d == 0 ? tiny : small); });
    const FeatureStats s = FeatureStats::compute({rows});
    EXPECT_EQ(s.stddev()[0], 1.0f);
    EXPECT_NEAR(s.stddev()[1], small, 1e-7f);
}

TEST(FeatureStats, NormaliseAndDenormaliseAreInverse) {
    const FeatureRows source = makeRows(50, [](int t, int d) { return std::sin(0.3f * t + d) * (d + 1) + d; });
    const FeatureStats s = FeatureStats::compute({source});
    FeatureRows rows = source;
    s.normalise(rows);
    // Normalised data has mean 0 and std 1 on every non-constant dim.
    const FeatureStats after = FeatureStats::compute({rows});
    for (int d = 0; d < rows.layout.dim(); ++d) {
        EXPECT_NEAR(after.mean()[d], 0.0f, 1e-5f) << d;
        EXPECT_NEAR(after.stddev()[d], 1.0f, 1e-4f) << d;
    }
    s.denormalise(rows);
    for (size_t i = 0; i < rows.values.size(); ++i) ASSERT_NEAR(rows.values[i], source.values[i], 1e-4f) << i;

    FeatureRows other{FeatureLayout{3}, 1, std::vector<float>(FeatureLayout{3}.dim(), 0.0f)};
    EXPECT_THROW(s.normalise(other), Error);
    EXPECT_THROW(s.denormalise(other), Error);
}

TEST(FeatureStats, RealFeaturesHaveTheDocumentedConstantDims) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const FeatureCodec codec(c.skeleton);
    const FeatureStats s = FeatureStats::compute({codec.encode(test::walkingMotion(c, 120, 30.0f)),
                                                  codec.encode(test::wavingMotion(c, 90, 30.0f))});
    const FeatureLayout lay = codec.layout();
    // The root's local x/z position and velocity are identically 0.
    for (int d : {lay.positionOffset(), lay.positionOffset() + 2, lay.velocityOffset(), lay.velocityOffset() + 2}) {
        EXPECT_NEAR(s.mean()[d], 0.0f, 1e-4f) << d;
        EXPECT_EQ(s.stddev()[d], 1.0f) << d;
    }
    EXPECT_GT(s.stddev()[2], 0.5f) << "forward root velocity varies between walking and waving";
}

TEST(FeatureStats, SavesAndLoadsStatsSafetensors) {
    const FeatureRows rows = makeRows(10, [](int t, int d) { return t * 0.1f + d; });
    const FeatureStats s = FeatureStats::compute({rows});
    const auto path = test::scratchDir() / "stats.safetensors";
    s.save(path);

    const SafeTensorsFile raw = readSafeTensors(path);
    EXPECT_EQ(raw.tensors.at("mean").shape, (std::vector<int64_t>{32}));
    EXPECT_EQ(raw.tensors.at("std").dtype, DType::F32);
    EXPECT_EQ(raw.metadata.at("feature_layout_version"), std::to_string(FeatureLayout::kVersion));
    EXPECT_EQ(raw.metadata.at("joints"), "2");
    EXPECT_EQ(raw.metadata.at("dim"), "32");
    EXPECT_EQ(raw.metadata.at("frames"), "10");

    const FeatureStats back = FeatureStats::load(path);
    EXPECT_EQ(back.layout().joints, 2);
    EXPECT_EQ(back.frames(), 10);
    EXPECT_EQ(back.mean(), s.mean());
    EXPECT_EQ(back.stddev(), s.stddev());
}

TEST(FeatureStats, LoadNamesTheBadField) {
    const FeatureStats s = FeatureStats::compute({makeRows(3, [](int t, int d) { return t + d * 1.0f; })});
    const auto dir = test::scratchDir();
    const auto good = dir / "stats.safetensors";
    s.save(good);
    auto variant = [&](const std::function<void(SafeTensorsFile&)>& edit) {
        SafeTensorsFile f = readSafeTensors(good);
        edit(f);
        const auto path = dir / "variant.safetensors";
        writeSafeTensors(f, path);
        return path;
    };
    expectErrorMentions([&] { FeatureStats::load(variant([](SafeTensorsFile& f) { f.tensors.erase("std"); })); }, "missing tensor 'std'");
    expectErrorMentions([&] { FeatureStats::load(variant([](SafeTensorsFile& f) { f.metadata["feature_layout_version"] = "99"; })); },
                        "'feature_layout_version' is 99");
    expectErrorMentions([&] { FeatureStats::load(variant([](SafeTensorsFile& f) { f.metadata.erase("joints"); })); },
                        "missing metadata field 'joints'");
    expectErrorMentions([&] { FeatureStats::load(variant([](SafeTensorsFile& f) { f.metadata["joints"] = "two"; })); },
                        "'joints' must be an integer");
    expectErrorMentions([&] { FeatureStats::load(variant([](SafeTensorsFile& f) { f.metadata["joints"] = "3"; })); },
                        "'dim' does not match");
    expectErrorMentions(
        [&] { FeatureStats::load(variant([](SafeTensorsFile& f) { f.tensors["mean"] = RawTensor::fromFloats(std::vector<float>(31), {31}); })); },
        "tensor 'mean' must have shape [32]");
    expectErrorMentions(
        [&] { FeatureStats::load(variant([](SafeTensorsFile& f) { f.tensors["std"] = RawTensor::fromFloats(std::vector<float>(32, 0.0f), {32}); })); },
        "must be finite and positive");
    expectErrorMentions([&] { FeatureStats::load(dir / "absent.safetensors"); }, "absent.safetensors");
}

TEST(FeatureStats, StreamingAccumulatorRejectsOtherLayoutsAndEmptyInput) {
    FeatureStats::Accumulator acc(FeatureLayout{2});
    EXPECT_THROW(acc.finish(), Error);
    FeatureRows other{FeatureLayout{3}, 1, std::vector<float>(FeatureLayout{3}.dim(), 0.0f)};
    EXPECT_THROW(acc.add(other), Error);
    acc.add(makeRows(2, [](int t, int) { return static_cast<float>(t); }));
    EXPECT_EQ(acc.frames(), 2);
    EXPECT_NEAR(acc.finish().mean()[0], 0.5f, 1e-6f);
    EXPECT_THROW(FeatureStats(FeatureLayout{2}, std::vector<float>(31), std::vector<float>(32, 1.0f)), Error);
}
