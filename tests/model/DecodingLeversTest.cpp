// The decoding-lever timings (`momask bench generate --levers`): every variant runs, on a tiny
// transformer, and shapes it cannot time are refused.
#include "engine/generate/DecodingLevers.h"

#include <gtest/gtest.h>

#include <cmath>

#include "TinyTransformer.h"
#include "engine/util/Error.h"

namespace momask::generate {
namespace {

TEST(DecodingLevers, EveryVariantRunsAndShapesOutsideTheLayoutAreRefused) {
    model::MaskedTransformer transformer(test::tinyTransformerConfig());
    transformer->train();
    const test::RandomText text = test::randomText({5}, 6, 12, 3);
    DecodingLeverShape shape;
    shape.latentLength = 6;
    shape.steps = 3;
    shape.repeats = 1;
    const DecodingLeverTimes t = timeDecodingLevers(transformer, text.features, text.padding, shape);
    for (double ms : {t.ours, t.textEveryStep, t.paddedSlots, t.separateBranches, t.fullSort, t.paddedText, t.gradMode,
                      t.allUndone}) {
        EXPECT_TRUE(std::isfinite(ms));
        EXPECT_GT(ms, 0.0);
    }
    EXPECT_TRUE(transformer->is_training()) << "the training flag is restored";

    shape.latentLength = 9;   // the layout holds 8
    EXPECT_THROW(timeDecodingLevers(transformer, text.features, text.padding, shape), Error);
    shape.latentLength = 0;
    EXPECT_THROW(timeDecodingLevers(transformer, text.features, text.padding, shape), Error);
    shape.latentLength = 6;
    shape.guidanceScale = 1.0;
    EXPECT_THROW(timeDecodingLevers(transformer, text.features, text.padding, shape), Error);
}

}  // namespace
}  // namespace momask::generate
