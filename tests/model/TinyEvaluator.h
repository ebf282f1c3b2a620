#pragma once
// A tiny motion-text evaluator config for the Bandai-like test character (D = 260, 130 essential
// dims) and the test caption tokenizer (120 pieces): width 32, one layer, no dropout, 64 frames.
#include "engine/model/EvaluatorConfig.h"

namespace momask::test {

inline model::EvaluatorConfig tinyEvaluator() {
    model::EvaluatorConfig c;
    c.maxFrames = 64;
    c.textVocab = 120;
    c.maxTextTokens = 24;
    c.dim = 32;
    c.layers = 1;
    c.heads = 2;
    c.feedForward = 64;
    c.dropout = 0.0;
    return c;
}

}  // namespace momask::test
