#include "engine/generate/GenerationFlops.h"

#include <algorithm>

namespace momask::generate {

namespace {

// [rows, in] x [in, out].
double linear(double rows, double in, double out) { return 2.0 * rows * in * out; }
// Scores and weighted values of attention with `queries` x `keys` positions, total width `width`.
double attention(double queries, double keys, double width) { return 4.0 * queries * keys * width; }
// Conv1d over `steps` positions.
double conv(double steps, double in, double out, double kernel) { return 2.0 * steps * in * out * kernel; }

double resnet(double steps, double width, size_t blocks) {
    return static_cast<double>(blocks) * (conv(steps, width, width, 3) + conv(steps, width, width, 1));
}

double textEncoderFlops(const model::T5Config& c, const GenerationShape& s) {
    const double L = s.textTokens, D = c.dModel, inner = c.innerDim();
    const double layer = 4.0 * linear(L, D, inner) + attention(L, L, inner) + 3.0 * linear(L, D, c.dFf);
    return s.prompts * c.numLayers * layer;
}

double transformerFlops(const model::TransformerConfig& c, const GenerationShape& s, int latentLength) {
    const double S = c.layout.validTotal(std::min(latentLength, c.layout.maxLatent)), L = s.textTokens, d = c.modelDim, F = c.feedForwardDim;
    const double guidedRows = 2.0 * s.motions;
    const double stepRows = s.guided ? guidedRows : s.motions;
    const double feedForward = 2.0 * linear(1, d, F);   // per position
    double once = guidedRows * linear(L, c.textDim, d);
    double perRow = linear(S, c.tokenEmbeddingDim, d) + linear(S, d, d) + linear(S, d, c.codebookSize);
    if (c.fuseMode == model::FuseMode::CrossAttention) {
        once += guidedRows * c.layers * linear(L, d, 2 * d);
        perRow += c.layers * (linear(S, d, 3 * d) + attention(S, S, d) + linear(S, d, d)    // self-attention
                              + 2.0 * linear(S, d, d) + attention(S, L, d)                 // cross-attention q, o
                              + S * feedForward);
    } else {
        const double n = S + L;
        perRow += c.layers * (linear(n, d, 3 * d) + attention(n, n, d) + linear(n, d, d) + n * feedForward);
    }
    return once + s.steps * stepRows * perRow;
}

double decoderFlops(const model::TokenizerConfig& c, const GenerationShape& s) {
    const double W = c.width;
    double steps = static_cast<double>(s.frames) / c.downFactor();
    double flops = conv(steps, c.codeDim, W, 3);
    for (int i = 0; i < c.downSampling; ++i) {
        flops += resnet(steps, W, c.dilations.size());
        steps *= 2.0;
        flops += conv(steps, W, W, 3) + linear(steps, W, 3 * W) + attention(steps, steps, W) + linear(steps, W, W);
    }
    flops += conv(steps, W, W, 3) + conv(steps, W, c.featureDim, 3);
    return s.motions * flops;
}

double refinerFlops(const model::RootRefinerConfig& c, const GenerationShape& s) {
    const double T = s.frames, W = c.width;
    return s.motions * (conv(T, c.inputDim(), W, 3) + resnet(T, W, c.dilations.size()) + conv(T, W, 2, 3));
}

}  // namespace

GenerationFlops generationFlops(const model::T5Config& textEncoder, const model::TransformerConfig& transformer,
                                const model::TokenizerConfig& tokenizer, const model::RootRefinerConfig* refiner,
                                const GenerationShape& shape) {
    GenerationFlops f;
    f.textEncoding = textEncoderFlops(textEncoder, shape);
    f.transformer = transformerFlops(transformer, shape, shape.frames / tokenizer.downFactor());
    f.decoding = decoderFlops(tokenizer, shape);
    f.refinement = refiner ? refinerFlops(*refiner, shape) : 0.0;
    return f;
}

}  // namespace momask::generate
