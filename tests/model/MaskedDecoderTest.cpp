#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <vector>

#include "TinyTransformer.h"
#include "engine/generate/MaskedDecoder.h"
#include "engine/model/MaskingSchedule.h"
#include "engine/model/SlotMask.h"
#include "engine/util/Error.h"

using namespace momask;
using generate::DecodeOptions;
using generate::DecodeRequest;
using generate::DecodeResult;
using generate::DecodeStatus;
using generate::GenerationProgress;
using generate::MaskedDecoder;

namespace {

struct Fixture {
    model::MaskedTransformer model;
    DecodeRequest request;
};

Fixture makeFixture(const std::vector<int64_t>& latentLengths) {
    torch::manual_seed(21);
    Fixture f{model::MaskedTransformer(test::tinyTransformerConfig()), {}};
    std::vector<int64_t> textLengths;
    for (size_t i = 0; i < latentLengths.size(); ++i) textLengths.push_back(2 + static_cast<int64_t>(i % 4));
    const auto text = test::randomText(textLengths, 6, f.model->config().textDim, 22);
    f.request.textFeatures = text.features;
    f.request.textPadding = text.padding;
    f.request.latentLengths = torch::tensor(latentLengths, torch::kInt64);
    return f;
}

DecodeOptions options(int steps, uint64_t seed = 1) {
    DecodeOptions o;
    o.steps = steps;
    o.guidanceScale = 3.0;
    o.seed = seed;
    return o;
}

std::vector<std::shared_ptr<const GenerationProgress>> decodeRecording(MaskedDecoder& decoder,
                                                                       const DecodeRequest& request,
                                                                       DecodeResult& result) {
    std::vector<std::shared_ptr<const GenerationProgress>> snapshots;
    result = decoder.decode(request, [&](std::shared_ptr<const GenerationProgress> p) { snapshots.push_back(p); });
    return snapshots;
}

}  // namespace

TEST(MaskedDecoder, FillsEveryValidSlotWithACodeAndLeavesPadSlotsPad) {
    Fixture f = makeFixture({8, 5, 2, 1});
    MaskedDecoder decoder(f.model, options(6));
    const DecodeResult result = decoder.decode(f.request);
    EXPECT_EQ(result.status, DecodeStatus::Completed);
    EXPECT_EQ(result.stepsCompleted, 6);
    const model::TransformerConfig& config = f.model->config();
    const torch::Tensor valid = model::validSlotMask(config.layout, f.request.latentLengths);
    ASSERT_EQ(result.tokens.sizes(), valid.sizes());
    EXPECT_TRUE(result.tokens.masked_select(valid).lt(config.codebookSize).all().item<bool>());
    EXPECT_TRUE(result.tokens.masked_select(valid).ge(0).all().item<bool>());
    EXPECT_TRUE(result.tokens.masked_select(valid.logical_not()).eq(config.padId()).all().item<bool>());
}

TEST(MaskedDecoder, NeverRevisitsFixedTokensAndFollowsTheSchedule) {
    Fixture f = makeFixture({8, 6, 3});
    const int steps = 7;
    MaskedDecoder decoder(f.model, options(steps));
    DecodeResult result;
    const auto snapshots = decodeRecording(decoder, f.request, result);
    ASSERT_EQ(snapshots.size(), static_cast<size_t>(steps));
    const model::TokenLayout& layout = f.model->config().layout;
    const std::vector<double> times = model::decodingTimes(steps);
    for (size_t b = 0; b < 3; ++b) {
        const int64_t n = f.request.latentLengths[static_cast<int64_t>(b)].item<int64_t>();
        const int64_t valid = layout.validTotal(static_cast<int>(n));
        for (int step = 0; step < steps; ++step) {
            const GenerationProgress& now = *snapshots[static_cast<size_t>(step)];
            EXPECT_EQ(now.step, step);
            EXPECT_EQ(now.steps, steps);
            // After step i, exactly Nv - k_{i+1} tokens are fixed.
            const int64_t stillMasked =
                step + 1 < steps ? model::maskCount(times[static_cast<size_t>(step + 1)], valid) : 0;
            EXPECT_NEAR(now.promptFraction(b), static_cast<double>(valid - stillMasked) / valid, 1e-12);
            if (step == 0) continue;
            const GenerationProgress& before = *snapshots[static_cast<size_t>(step - 1)];
            for (int s = 0; s < layout.scaleCount(); ++s) {
                const auto& was = before.prompts[b].scaleTokens[static_cast<size_t>(s)];
                const auto& is = now.prompts[b].scaleTokens[static_cast<size_t>(s)];
                ASSERT_EQ(was.size(), static_cast<size_t>(layout.validTokens(s, static_cast<int>(n))));
                ASSERT_EQ(was.size(), is.size());
                for (size_t i = 0; i < was.size(); ++i) {
                    if (was[i] >= 0) {
                        EXPECT_EQ(is[i], was[i]) << "prompt " << b << " scale " << s << " slot " << i;
                    }
                }
                EXPECT_GE(now.prompts[b].scaleFraction[static_cast<size_t>(s)],
                          before.prompts[b].scaleFraction[static_cast<size_t>(s)]);
            }
        }
        // The last snapshot shows the result, every scale complete.
        const auto& last = snapshots.back()->prompts[b];
        const auto blocks = model::splitByScale(layout, result.tokens);
        for (int s = 0; s < layout.scaleCount(); ++s) {
            EXPECT_DOUBLE_EQ(last.scaleFraction[static_cast<size_t>(s)], 1.0);
            const auto& codes = last.scaleTokens[static_cast<size_t>(s)];
            for (size_t i = 0; i < codes.size(); ++i) {
                EXPECT_EQ(
                    codes[i],
                    blocks[static_cast<size_t>(s)][static_cast<int64_t>(b)][static_cast<int64_t>(i)].item<int64_t>());
            }
        }
    }
}

TEST(MaskedDecoder, CoarseToFineCompletesEachScaleBeforeTheNextOneStarts) {
    Fixture f = makeFixture({8, 6, 3});
    const int steps = 4;
    DecodeOptions o = options(steps);
    o.coarseToFine = true;
    MaskedDecoder decoder(f.model, o);
    DecodeResult result;
    const auto snapshots = decodeRecording(decoder, f.request, result);
    const model::TokenLayout& layout = f.model->config().layout;
    const int scales = layout.scaleCount();
    ASSERT_EQ(snapshots.size(), static_cast<size_t>(scales * steps));
    EXPECT_EQ(result.stepsCompleted, scales * steps);
    const std::vector<double> times = model::decodingTimes(steps);
    for (size_t b = 0; b < 3; ++b) {
        const int n = static_cast<int>(f.request.latentLengths[static_cast<int64_t>(b)].item<int64_t>());
        for (int stage = 0; stage < scales; ++stage) {
            for (int step = 0; step < steps; ++step) {
                const GenerationProgress& now = *snapshots[static_cast<size_t>(stage * steps + step)];
                EXPECT_EQ(now.steps, scales * steps);
                const std::vector<double>& fraction = now.prompts[b].scaleFraction;
                for (int s = 0; s < stage; ++s) EXPECT_DOUBLE_EQ(fraction[static_cast<size_t>(s)], 1.0);
                for (int s = stage + 1; s < scales; ++s) EXPECT_DOUBLE_EQ(fraction[static_cast<size_t>(s)], 0.0);
                // The stage's own scale follows the schedule over its Nv tokens.
                const int64_t valid = layout.validTokens(stage, n);
                const int64_t stillMasked = step + 1 < steps ? model::maskCount(times[static_cast<size_t>(step + 1)], valid) : 0;
                EXPECT_NEAR(fraction[static_cast<size_t>(stage)], static_cast<double>(valid - stillMasked) / valid, 1e-12)
                    << "prompt " << b << " stage " << stage << " step " << step;
            }
        }
    }
    const torch::Tensor valid = model::validSlotMask(layout, f.request.latentLengths);
    EXPECT_TRUE(result.tokens.masked_select(valid).lt(f.model->config().codebookSize).all().item<bool>());
    EXPECT_TRUE(result.tokens.masked_select(valid.logical_not()).eq(f.model->config().padId()).all().item<bool>());

    // Cancelled after the coarse scale: it is complete, the finer ones still MASK.
    std::atomic<bool> cancel{false};
    const DecodeResult cut = decoder.decode(
        f.request, [&](std::shared_ptr<const GenerationProgress> p) { cancel = p->step == steps - 1; }, &cancel);
    EXPECT_EQ(cut.status, DecodeStatus::Cancelled);
    EXPECT_EQ(cut.stepsCompleted, steps);
    const auto blocks = model::splitByScale(layout, cut.tokens);
    const auto validBlocks = model::splitByScale(layout, valid);
    EXPECT_TRUE(blocks[0].masked_select(validBlocks[0]).lt(f.model->config().codebookSize).all().item<bool>());
    for (int s = 1; s < scales; ++s)
        EXPECT_TRUE(blocks[static_cast<size_t>(s)].masked_select(validBlocks[static_cast<size_t>(s)]).eq(f.model->config().maskId()).all().item<bool>());
}

TEST(MaskedDecoder, TimeOrderFixesTheEarliestSlotsFirst) {
    Fixture f = makeFixture({8, 6, 3});
    DecodeOptions o = options(5);
    o.timeOrder = true;
    MaskedDecoder decoder(f.model, o);
    DecodeResult result;
    const auto snapshots = decodeRecording(decoder, f.request, result);
    const model::TokenLayout& layout = f.model->config().layout;
    ASSERT_EQ(snapshots.size(), 5u);
    for (size_t step = 0; step < snapshots.size(); ++step) {
        for (size_t b = 0; b < 3; ++b) {
            // Every fixed slot comes before every free one in time (a coarser one first at equal times).
            double lastFixed = -1.0, firstFree = 1e9;
            const generate::PromptProgress& prompt = snapshots[step]->prompts[b];
            for (int s = 0; s < layout.scaleCount(); ++s) {
                const std::vector<int32_t>& codes = prompt.scaleTokens[static_cast<size_t>(s)];
                for (size_t j = 0; j < codes.size(); ++j) {
                    const int slot = layout.firstSlot(s) + static_cast<int>(j);
                    const double key = layout.slotTime(slot) + 1e-3 * s;
                    if (codes[j] >= 0) {
                        lastFixed = std::max(lastFixed, key);
                    } else {
                        firstFree = std::min(firstFree, key);
                    }
                }
            }
            EXPECT_LT(lastFixed, firstFree) << "step " << step << " prompt " << b;
            if (step + 1 == snapshots.size()) {
                EXPECT_EQ(firstFree, 1e9) << "the last step fixes every slot";
            }
        }
    }
    const torch::Tensor valid = model::validSlotMask(layout, f.request.latentLengths);
    EXPECT_TRUE(result.tokens.masked_select(valid).lt(f.model->config().codebookSize).all().item<bool>());
}

TEST(MaskedDecoder, StopsAfterTheStepDuringWhichCancelWasRequested) {
    Fixture f = makeFixture({8, 4});
    MaskedDecoder decoder(f.model, options(10));
    std::atomic<bool> cancel{false};
    int calls = 0;
    const DecodeResult result = decoder.decode(
        f.request,
        [&](std::shared_ptr<const GenerationProgress> p) {
            ++calls;
            if (p->step == 2) cancel = true;
        },
        &cancel);
    EXPECT_EQ(result.status, DecodeStatus::Cancelled);
    EXPECT_EQ(result.stepsCompleted, 3);
    EXPECT_EQ(calls, 3);
    // Not-yet-fixed slots come back as MASK.
    EXPECT_TRUE(result.tokens.eq(f.model->config().maskId()).any().item<bool>());

    std::atomic<bool> already{true};
    const DecodeResult none = decoder.decode(f.request, {}, &already);
    EXPECT_EQ(none.status, DecodeStatus::Cancelled);
    EXPECT_EQ(none.stepsCompleted, 0);
}

TEST(MaskedDecoder, SameSeedSameTokensOtherSeedOtherTokens) {
    Fixture f = makeFixture({8, 7, 5});
    MaskedDecoder a(f.model, options(5, 42));
    MaskedDecoder b(f.model, options(5, 42));
    MaskedDecoder c(f.model, options(5, 43));
    const torch::Tensor first = a.decode(f.request).tokens;
    EXPECT_TRUE(first.equal(a.decode(f.request).tokens));
    EXPECT_TRUE(first.equal(b.decode(f.request).tokens));
    EXPECT_FALSE(first.equal(c.decode(f.request).tokens));
}

TEST(MaskedDecoder, ChoiceTemperatureVariesWhatIsFixedFirstButKeepsTheSchedule) {
    Fixture f = makeFixture({8, 7, 5});
    const int steps = 5;
    DecodeOptions noisy = options(steps, 42);
    noisy.choiceTemperature = 4.5;
    MaskedDecoder greedy(f.model, options(steps, 42)), chooser(f.model, noisy);
    DecodeResult greedyResult, noisyResult;
    const auto greedySteps = decodeRecording(greedy, f.request, greedyResult);
    const auto noisySteps = decodeRecording(chooser, f.request, noisyResult);
    EXPECT_TRUE(noisyResult.tokens.equal(chooser.decode(f.request).tokens));   // still reproducible
    EXPECT_FALSE(noisyResult.tokens.equal(greedyResult.tokens));
    // The same number of slots is fixed after every step (ranked over all scales), not the same slots.
    bool otherSlots = false;
    for (int step = 0; step + 1 < steps; ++step) {
        for (size_t b = 0; b < 3; ++b) {
            const auto& g = greedySteps[static_cast<size_t>(step)]->prompts[b];
            const auto& n = noisySteps[static_cast<size_t>(step)]->prompts[b];
            EXPECT_DOUBLE_EQ(greedySteps[static_cast<size_t>(step)]->promptFraction(b),
                             noisySteps[static_cast<size_t>(step)]->promptFraction(b));
            for (size_t s = 0; s < g.scaleTokens.size(); ++s)
                for (size_t i = 0; i < g.scaleTokens[s].size(); ++i)
                    otherSlots |= (g.scaleTokens[s][i] >= 0) != (n.scaleTokens[s][i] >= 0);
        }
    }
    EXPECT_TRUE(otherSlots);
}

TEST(MaskedDecoder, KeepsInpaintingTokensFixedFromTheStart) {
    Fixture f = makeFixture({8, 6});
    const model::TransformerConfig& config = f.model->config();
    const int64_t slots = config.layout.totalSlots();
    const torch::Tensor valid = model::validSlotMask(config.layout, f.request.latentLengths);
    // Keep the first half of each scale's valid slots (a temporal prefix) with given codes.
    f.request.keepMask = torch::zeros({2, slots}, torch::kBool);
    for (int s = 0; s < config.layout.scaleCount(); ++s) {
        f.request.keepMask.narrow(1, config.layout.firstSlot(s), config.layout.slots(s) / 4).fill_(true);
    }
    f.request.keepMask.logical_and_(valid);
    f.request.keepTokens = torch::randint(0, config.codebookSize, {2, slots}, torch::kInt64);
    MaskedDecoder decoder(f.model, options(4));
    DecodeResult result;
    const auto snapshots = decodeRecording(decoder, f.request, result);
    EXPECT_TRUE(
        result.tokens.masked_select(f.request.keepMask).equal(f.request.keepTokens.masked_select(f.request.keepMask)));
    EXPECT_TRUE(result.tokens.masked_select(valid).lt(config.codebookSize).all().item<bool>());
    // Kept slots count as fixed from the first snapshot on; Nv counts only the free slots.
    const int64_t kept = f.request.keepMask[0].sum().item<int64_t>();
    const int64_t free = valid[0].sum().item<int64_t>() - kept;
    const int64_t stillMasked = model::maskCount(model::decodingTimes(4)[1], free);
    EXPECT_NEAR(snapshots.front()->promptFraction(0),
                static_cast<double>(kept + free - stillMasked) / static_cast<double>(kept + free), 1e-12);

    f.request.keepMask = f.request.keepMask.logical_or(valid.logical_not());  // beyond the length: refused
    EXPECT_THROW(decoder.decode(f.request), Error);
}

TEST(MaskedDecoder, ScalesDecodesOnlyTheCoarsestAndLeavesTheFinerOnesMask) {
    Fixture f = makeFixture({8, 5, 2});
    const model::TransformerConfig& config = f.model->config();
    const model::TokenLayout& layout = config.layout;
    const torch::Tensor valid = model::validSlotMask(layout, f.request.latentLengths);
    const auto validBlocks = model::splitByScale(layout, valid);
    for (bool coarseToFine : {false, true}) {
        DecodeOptions o = options(4);
        o.scales = 1;
        o.coarseToFine = coarseToFine;
        const DecodeResult result = MaskedDecoder(f.model, o).decode(f.request);
        EXPECT_EQ(result.stepsCompleted, 4) << "one stage only";
        const auto blocks = model::splitByScale(layout, result.tokens);
        EXPECT_TRUE(blocks[0].masked_select(validBlocks[0]).lt(config.codebookSize).all().item<bool>());
        EXPECT_TRUE(blocks[1].masked_select(validBlocks[1]).eq(config.maskId()).all().item<bool>());
        EXPECT_TRUE(result.tokens.masked_select(valid.logical_not()).eq(config.padId()).all().item<bool>());
    }
    DecodeOptions every = options(4);
    every.scales = layout.scaleCount() + 3;  // more than the model has: every scale
    EXPECT_TRUE(MaskedDecoder(f.model, every).decode(f.request).tokens.masked_select(valid).lt(config.codebookSize).all().item<bool>());
}

TEST(MaskedDecoder, RestoresTheTrainingFlagAndValidatesOptions) {
    Fixture f = makeFixture({4});
    f.model->train();
    MaskedDecoder decoder(f.model, options(2));
    decoder.decode(f.request);
    EXPECT_TRUE(f.model->is_training());
    DecodeOptions bad = options(0);
    EXPECT_THROW(MaskedDecoder(f.model, bad), Error);
    bad = options(3);
    bad.temperature = 0.0;
    EXPECT_THROW(MaskedDecoder(f.model, bad), Error);
    bad = options(3);
    bad.choiceTemperature = -1.0;
    EXPECT_THROW(MaskedDecoder(f.model, bad), Error);
    bad = options(3);
    bad.scales = -1;
    EXPECT_THROW(MaskedDecoder(f.model, bad), Error);
}
