#include <gtest/gtest.h>

#include <cmath>

#include "TinyTransformer.h"
#include "engine/model/MaskedTransformer.h"
#include "engine/model/SlotMask.h"
#include "engine/model/TokenCorruption.h"
#include "engine/util/Error.h"

using namespace momask::model;

namespace {

constexpr int64_t kCodes = 512;
const TokenLayout kLayout{{2, 1}, 80};  // 120 slots, like the paper

struct Batch {
    torch::Tensor tokens;  // codes on valid slots, PAD elsewhere
    torch::Tensor valid;
};

Batch randomBatch(int64_t batch, uint64_t seed) {
    torch::Generator generator = at::detail::createCPUGenerator(seed);
    const torch::Tensor lengths = torch::randint(1, kLayout.maxLatent + 1, {batch}, generator, torch::kInt64);
    const torch::Tensor valid = validSlotMask(kLayout, lengths);
    const torch::Tensor codes = torch::randint(0, kCodes, {batch, kLayout.totalSlots()}, generator, torch::kInt64);
    return {codes.masked_fill(valid.logical_not(), kCodes + 1), valid};
}

// The corruption of `batch` under `config`, given the slots' layout, drawn from `seed`; its mask set
// must stay within the valid slots.
CorruptedTokens corruptWithLayout(const Batch& batch, const CorruptionConfig& config, uint64_t seed) {
    torch::Generator generator = at::detail::createCPUGenerator(seed);
    CorruptedTokens c = corruptTokens(batch.tokens, batch.valid, kCodes, config, generator, &kLayout);
    EXPECT_FALSE(c.maskSet.logical_and(batch.valid.logical_not()).any().item<bool>());
    return c;
}

double fraction(const torch::Tensor& part, const torch::Tensor& whole) {
    return part.sum().item<double>() / whole.sum().item<double>();
}

}  // namespace

TEST(TokenCorruption, SplitsTheMaskSetTenSeventyNineEleven) {
    const Batch batch = randomBatch(3000, 1);
    torch::Generator generator = at::detail::createCPUGenerator(7);
    const CorruptedTokens c = corruptTokens(batch.tokens, batch.valid, kCodes, CorruptionConfig{}, generator);
    const torch::Tensor m = c.maskSet;
    const torch::Tensor masked = m.logical_and(c.inputs == kCodes);
    const torch::Tensor unchanged = m.logical_and(c.inputs == batch.tokens);
    const torch::Tensor randomised = m.logical_and(masked.logical_not()).logical_and(unchanged.logical_not());
    // 10 % random (a random code equals the true one with p = 1/K, counted as unchanged), 90 % x 88 % MASK.
    EXPECT_NEAR(fraction(randomised, m), 0.1 * (1.0 - 1.0 / kCodes), 0.01);
    EXPECT_NEAR(fraction(masked, m), 0.9 * 0.88, 0.01);
    EXPECT_NEAR(fraction(unchanged, m), 0.9 * 0.12 + 0.1 / kCodes, 0.01);
    EXPECT_TRUE(c.inputs.masked_select(randomised).lt(kCodes).all().item<bool>());
}

TEST(TokenCorruption, NeverTouchesPadAndMasksOnlyValidSlots) {
    const Batch batch = randomBatch(500, 2);
    torch::Generator generator = at::detail::createCPUGenerator(8);
    const CorruptedTokens c = corruptTokens(batch.tokens, batch.valid, kCodes, CorruptionConfig{}, generator);
    const torch::Tensor pad = batch.valid.logical_not();
    EXPECT_FALSE(c.maskSet.logical_and(pad).any().item<bool>());
    EXPECT_TRUE(c.inputs.masked_select(pad).eq(kCodes + 1).all().item<bool>());
    EXPECT_TRUE(c.inputs.masked_select(batch.valid).lt(kCodes + 1).all().item<bool>());  // no PAD inside
}

TEST(TokenCorruption, MaskCountFollowsTheCosineScheduleOverAllSlots) {
    const int64_t batch = 4000;
    const torch::Tensor lengths = torch::full({batch}, kLayout.maxLatent, torch::kInt64);  // all valid: M = chosen
    const torch::Tensor valid = validSlotMask(kLayout, lengths);
    const torch::Tensor tokens = torch::zeros({batch, kLayout.totalSlots()}, torch::kInt64);
    torch::Generator generator = at::detail::createCPUGenerator(9);
    const CorruptedTokens c = corruptTokens(tokens, valid, kCodes, CorruptionConfig{}, generator);
    const torch::Tensor perSample = c.maskSet.sum(1).to(torch::kFloat64);
    EXPECT_GE(perSample.min().item<double>(), 1.0);
    // E[round(S cos(pi tau / 2))] = S * 2 / pi for tau ~ U(0, 1).
    EXPECT_NEAR(perSample.mean().item<double>() / kLayout.totalSlots(), 2.0 / M_PI, 0.01);
}

TEST(TokenCorruption, PerturbsOutsideTheMaskSetAndDropsConditions) {
    const Batch batch = randomBatch(3000, 3);
    torch::Generator generator = at::detail::createCPUGenerator(10);
    CorruptionConfig config;
    config.perturbProb = 0.2;
    config.conditionDropProb = 0.3;
    const CorruptedTokens c = corruptTokens(batch.tokens, batch.valid, kCodes, config, generator);
    const torch::Tensor outside = batch.valid.logical_and(c.maskSet.logical_not());
    const torch::Tensor changed = outside.logical_and(c.inputs != batch.tokens);
    EXPECT_NEAR(fraction(changed, outside), 0.2 * (1.0 - 1.0 / kCodes), 0.01);
    EXPECT_FALSE(c.inputs.masked_select(outside).eq(kCodes).any().item<bool>());  // never MASK outside M
    EXPECT_NEAR(c.dropCondition.to(torch::kFloat64).mean().item<double>(), 0.3, 0.03);
}

TEST(TokenCorruption, SameSeedSameCorruption) {
    const Batch batch = randomBatch(16, 4);
    torch::Generator a = at::detail::createCPUGenerator(5);
    torch::Generator b = at::detail::createCPUGenerator(5);
    torch::Generator other = at::detail::createCPUGenerator(6);
    const CorruptedTokens ca = corruptTokens(batch.tokens, batch.valid, kCodes, CorruptionConfig{}, a);
    const CorruptedTokens cb = corruptTokens(batch.tokens, batch.valid, kCodes, CorruptionConfig{}, b);
    const CorruptedTokens co = corruptTokens(batch.tokens, batch.valid, kCodes, CorruptionConfig{}, other);
    EXPECT_TRUE(ca.inputs.equal(cb.inputs));
    EXPECT_TRUE(ca.maskSet.equal(cb.maskSet));
    EXPECT_FALSE(ca.inputs.equal(co.inputs));
}

TEST(TokenCorruption, TrainingLossIsOverTheMaskSetOnly) {
    torch::manual_seed(0);
    MaskedTransformer model(momask::test::tinyTransformerConfig());
    const TokenLayout& layout = model->config().layout;
    const auto text = momask::test::randomText({5, 3, 6}, 6, model->config().textDim, 11);
    const torch::Tensor lengths = torch::tensor({8, 6, 2}, torch::kInt64);
    const torch::Tensor valid = validSlotMask(layout, lengths);
    torch::Generator tokenGenerator = at::detail::createCPUGenerator(12);
    const torch::Tensor codes = torch::randint(0, 16, {3, layout.totalSlots()}, tokenGenerator, torch::kInt64);
    const torch::Tensor padded = codes.masked_fill(valid.logical_not(), model->config().padId());

    torch::Generator g1 = at::detail::createCPUGenerator(13);
    torch::Generator g2 = at::detail::createCPUGenerator(13);
    torch::Generator g3 = at::detail::createCPUGenerator(13);
    // Codes beyond the lengths are ignored (replaced by PAD).
    const TrainingLoss withGarbage = model->trainingLoss(codes, lengths, text.features, text.padding, g1);
    const TrainingLoss clean = model->trainingLoss(padded, lengths, text.features, text.padding, g2);
    EXPECT_FLOAT_EQ(withGarbage.loss.item<float>(), clean.loss.item<float>());
    // ... including the tokenizer's "no token" -1 past the valid length (MotionTokenizer::encode).
    torch::Generator g4 = at::detail::createCPUGenerator(13);
    const TrainingLoss unfilled =
        model->trainingLoss(codes.masked_fill(valid.logical_not(), -1), lengths, text.features, text.padding, g4);
    EXPECT_FLOAT_EQ(unfilled.loss.item<float>(), clean.loss.item<float>());
    // The loss counts exactly the mask set of the corruption drawn from the same generator state.
    const CorruptedTokens c = corruptTokens(padded, valid, 16, model->config().corruption, g3);
    EXPECT_EQ(clean.maskedSlots, c.maskSet.sum().item<int64_t>());
    EXPECT_GT(clean.maskedSlots, 0);
    EXPECT_NEAR(clean.loss.item<double>(), std::log(16.0), 0.5);  // near-uniform logits at init
    EXPECT_GE(clean.accuracy, 0.0);
    EXPECT_LE(clean.accuracy, 1.0);
    // The loss has gradients for every parameter that the masked slots reach.
    clean.loss.backward();
    for (const auto& p : model->named_parameters()) {
        ASSERT_TRUE(p.value().grad().defined()) << p.key();
    }
}

TEST(TokenCorruption, ByScaleHidesOneScalePartlyAndEveryFinerOneWholeBehindTheCoarserOnes) {
    const Batch batch = randomBatch(400, 4);
    const torch::Tensor slotScale = slotScaleIndex(kLayout);
    CorruptionConfig byScale;
    byScale.scaleMaskProb = 1.0;
    const CorruptedTokens c = corruptWithLayout(batch, byScale, 11);
    int chosenFine = 0;
    for (int64_t b = 0; b < 400; ++b) {
        const torch::Tensor m = c.maskSet[b], v = batch.valid[b];
        const torch::Tensor coarse = v.logical_and(slotScale == 0), fine = v.logical_and(slotScale == 1);
        const int64_t coarseMasked = m.logical_and(coarse).sum().item<int64_t>();
        const int64_t fineMasked = m.logical_and(fine).sum().item<int64_t>();
        if (coarseMasked == 0) {
            ++chosenFine;   // scale 1 chosen: the coarse scale given, the fine one partly masked
            EXPECT_GE(fineMasked, 1);
        } else {
            EXPECT_EQ(fineMasked, fine.sum().item<int64_t>()) << "scale 0 chosen: every fine slot masked";
        }
    }
    EXPECT_NEAR(chosenFine / 400.0, 0.5, 0.1);

    // Probability 0 draws the reference corruption, with or without the slot scales.
    torch::Generator a = at::detail::createCPUGenerator(12), b = at::detail::createCPUGenerator(12);
    const CorruptedTokens plain = corruptTokens(batch.tokens, batch.valid, kCodes, CorruptionConfig{}, a);
    const CorruptedTokens given = corruptTokens(batch.tokens, batch.valid, kCodes, CorruptionConfig{}, b, &kLayout);
    EXPECT_TRUE(plain.inputs.equal(given.inputs));
    EXPECT_TRUE(plain.maskSet.equal(given.maskSet));
    torch::Generator g = at::detail::createCPUGenerator(13);
    EXPECT_THROW(corruptTokens(batch.tokens, batch.valid, kCodes, byScale, g), momask::Error);
}

TEST(TokenCorruption, BySpanHidesOneStretchOfTimeInEveryScale) {
    const Batch batch = randomBatch(400, 5);
    CorruptionConfig bySpan;
    bySpan.spanMaskProb = 1.0;
    const CorruptedTokens c = corruptWithLayout(batch, bySpan, 14);
    double widthShare = 0.0;
    for (int64_t b = 0; b < 400; ++b) {
        const torch::Tensor m = c.maskSet[b], v = batch.valid[b];
        // The fine scale (factor 1): one run of masked frames [start, stop).
        const int64_t n = v.narrow(0, kLayout.firstSlot(1), kLayout.slots(1)).sum().item<int64_t>();
        const torch::Tensor fine = m.narrow(0, kLayout.firstSlot(1), n);
        const torch::Tensor at = fine.nonzero().view(-1);
        ASSERT_GE(at.numel(), 1) << "sample " << b;
        const int64_t start = at[0].item<int64_t>(), stop = at[-1].item<int64_t>() + 1;
        EXPECT_EQ(stop - start, at.numel()) << "one run, sample " << b;
        widthShare += static_cast<double>(stop - start) / static_cast<double>(n);
        // A coarse slot k (frames 2k, 2k + 1) is masked exactly when it overlaps the run.
        for (int64_t k = 0; k < n / 2; ++k) {
            const bool overlaps = 2 * k < stop && 2 * k + 2 > start;
            EXPECT_EQ(m[kLayout.firstSlot(0) + k].item<bool>(), overlaps) << "sample " << b << " coarse slot " << k;
        }
    }
    EXPECT_NEAR(widthShare / 400.0, 2.0 / M_PI, 0.06);   // the cosine ratio, on average
    torch::Generator g = at::detail::createCPUGenerator(15);
    EXPECT_THROW(corruptTokens(batch.tokens, batch.valid, kCodes, bySpan, g), momask::Error);
}
