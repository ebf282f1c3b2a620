#include "engine/model/MultiScaleQuantizer.h"

#include <cmath>
#include <string>

#include "engine/model/ConvBlocks.h"
#include "engine/model/TensorIO.h"
#include "engine/util/Error.h"

namespace momask::model {

namespace F = torch::nn::functional;

namespace {

const char* kQuantizerWhere = "MultiScaleQuantizer";

// `count` rows drawn at random from vectors [M, C]: without replacement when M >= count.
torch::Tensor drawRows(const torch::Tensor& vectors, int64_t count) {
    const int64_t m = vectors.size(0);
    const auto opts = torch::TensorOptions().dtype(torch::kLong).device(vectors.device());
    const auto rows = m >= count ? torch::randperm(m, opts).slice(0, 0, count) : torch::randint(m, {count}, opts);
    return vectors.index_select(0, rows);
}

}  // namespace

struct MultiScaleQuantizerImpl::Pass {
    torch::Tensor reconstruction;          // fhat [B, C, N], no gradient
    torch::Tensor commit;                  // scalar, with gradient to the latents
    std::vector<torch::Tensor> tokens;     // per scale [B, N / s]
    torch::Tensor validVectors;            // [M, C] valid residual vectors of all scales
    torch::Tensor validIndices;            // [M] their codes
    std::vector<double> residualNorms;
};

MultiScaleQuantizerImpl::MultiScaleQuantizerImpl(QuantizerOptions options) : options_(std::move(options)) {
    if (options_.scales.empty() || options_.scales.back() != 1)
        throw errorAt(kQuantizerWhere, 0, "scales must be non-empty and end with 1");
    const int64_t k = options_.codebookSize, c = options_.codeDim;
    codebook_ = register_buffer("codebook", torch::zeros({k, c}));
    codeSum_ = register_buffer("code_sum", torch::zeros({k, c}));
    codeCount_ = register_buffer("code_count", torch::zeros({k}));
}

bool MultiScaleQuantizerImpl::initialised() const { return codeCount_.sum().item<double>() > 0; }

torch::Tensor MultiScaleQuantizerImpl::nearest(const torch::Tensor& vectors, bool stochastic) const {
    const auto distance = vectors.pow(2).sum(1, true) - 2 * vectors.matmul(codebook_.t()) +
                          codebook_.pow(2).sum(1).unsqueeze(0);   // [M, K]
    if (!stochastic) return distance.argmin(1);
    const auto u = torch::rand_like(distance);
    const auto gumbel = -torch::log(torch::clamp_min(-torch::log(torch::clamp_min(u, 1e-20)), 1e-20));
    return (-distance / options_.gumbelTemperature + gumbel).argmax(1);
}

torch::Tensor MultiScaleQuantizerImpl::upsample(const torch::Tensor& codes, int scale, int64_t steps) const {
    if (scale == 1) return codes;
    return F::interpolate(codes, F::InterpolateFuncOptions()
                                     .size(std::vector<int64_t>{steps})
                                     .mode(torch::kLinear)
                                     .align_corners(false));
}

MultiScaleQuantizerImpl::Pass MultiScaleQuantizerImpl::quantize(const torch::Tensor& latents,
                                                                const torch::Tensor& latentLengths, bool training) {
    if (latents.dim() != 3 || latents.size(1) != options_.codeDim)
        throw errorAt(kQuantizerWhere, 0, "latents must be [B, " + std::to_string(options_.codeDim) + ", N], got " +
                                     shapeString(latents.sizes()));
    const int64_t b = latents.size(0), c = latents.size(1), n = latents.size(2);
    if (latentLengths.dim() != 1 || latentLengths.size(0) != b)
        throw errorAt(kQuantizerWhere, 0, "latent lengths must be [" + std::to_string(b) + "], got " +
                                     shapeString(latentLengths.sizes()));
    const auto lengths = latentLengths.to(latents.device(), torch::kLong);
    if (lengths.numel() > 0 && (lengths.min().item<int64_t>() < 1 || lengths.max().item<int64_t>() > n))
        throw errorAt(kQuantizerWhere, 0, "latent lengths must be in [1, " + std::to_string(n) + "]");

    Pass pass;
    torch::NoGradGuard noGrad;
    const auto valid = (~paddingMask(lengths, n)).unsqueeze(1).to(latents.dtype());   // [B, 1, N]
    const auto validSteps = valid.sum();
    auto residual = latents.detach() * valid;
    auto reconstruction = torch::zeros_like(residual);
    std::vector<torch::Tensor> vectorsPerScale, indicesPerScale, commitPerScale;
    for (size_t i = 0; i < options_.scales.size(); ++i) {
        const int s = options_.scales[i];
        if (n % s != 0)
            throw errorAt(kQuantizerWhere, 0, std::to_string(n) + " latent steps are not divisible by scale " +
                                         std::to_string(s) + "; pad batches to a multiple of the coarsest scale");
        const int64_t slots = n / s;
        residual = residual * valid;
        const auto pooled = s == 1 ? residual : F::avg_pool1d(residual, F::AvgPool1dFuncOptions(s).stride(s));
        const auto vectors = pooled.permute({0, 2, 1}).reshape({b * slots, c});
        const auto slotValid = (~paddingMask(torch::div(lengths, s, "floor"), slots)).reshape({-1});   // [B * slots]
        const auto validVectors = vectors.index({slotValid});
        if (training && i == 0 && !initialised()) initialiseCodebook(validVectors);

        auto indices = nearest(vectors, training).masked_fill(~slotValid, -1);
        const auto codes = codebook_.index_select(0, indices.clamp_min(0)) * slotValid.unsqueeze(1).to(codebook_.dtype());
        const auto up = upsample(codes.reshape({b, slots, c}).permute({0, 2, 1}), s, n);
        residual = residual - up;
        reconstruction = reconstruction + up;

        {
            torch::AutoGradMode withGrad(true);
            commitPerScale.push_back(((latents - reconstruction).pow(2) * valid).sum() / (validSteps * c));
        }
        pass.residualNorms.push_back(((residual * valid).norm(2, {1}).sum() / validSteps).item<double>());
        pass.tokens.push_back(indices.reshape({b, slots}));
        vectorsPerScale.push_back(validVectors);
        indicesPerScale.push_back(indices.index({slotValid}));
    }
    {
        torch::AutoGradMode withGrad(true);
        pass.commit = torch::stack(commitPerScale).mean();
    }
    pass.reconstruction = reconstruction;
    pass.validVectors = torch::cat(vectorsPerScale);
    pass.validIndices = torch::cat(indicesPerScale);
    return pass;
}

void MultiScaleQuantizerImpl::initialiseCodebook(const torch::Tensor& vectors) {
    const int64_t k = options_.codebookSize;
    if (vectors.size(0) == 0) throw errorAt(kQuantizerWhere, 0, "cannot initialise the codebook from an empty batch");
    auto init = drawRows(vectors, k);
    if (vectors.size(0) < k) init = init + torch::randn_like(init) * (0.01 / std::sqrt(double(options_.codeDim)));
    codebook_.copy_(init);
    codeSum_.copy_(init);
    codeCount_.fill_(1.0);
}

int64_t MultiScaleQuantizerImpl::updateCodebook(const torch::Tensor& vectors, const torch::Tensor& indices) {
    const double mu = options_.emaDecay;
    const auto counts = torch::zeros_like(codeCount_).index_add_(0, indices, torch::ones_like(indices, codeCount_.options()));
    const auto sums = torch::zeros_like(codeSum_).index_add_(0, indices, vectors);
    codeSum_.mul_(mu).add_(sums, 1.0 - mu);
    codeCount_.mul_(mu).add_(counts, 1.0 - mu);
    auto updated = codeSum_ / codeCount_.unsqueeze(1);
    const auto dead = (codeCount_ < options_.deadCodeThreshold).nonzero().reshape({-1});
    const int64_t deadCount = dead.size(0);
    if (deadCount > 0) updated.index_copy_(0, dead, drawRows(vectors, deadCount));
    codebook_.copy_(updated);
    return deadCount;
}

QuantizerOutput MultiScaleQuantizerImpl::forward(const torch::Tensor& latents, const torch::Tensor& latentLengths) {
    const bool training = is_training();
    Pass pass = quantize(latents, latentLengths, training);
    QuantizerOutput out;
    {
        torch::NoGradGuard noGrad;
        const auto counts = torch::bincount(pass.validIndices, {}, options_.codebookSize).to(latents.dtype());
        const auto p = counts / counts.sum();
        out.perplexity = torch::exp(-(p * torch::log(p + 1e-10)).sum());
        out.usedCodes = (counts > 0).sum().item<int64_t>();
        if (training) out.revivedCodes = updateCodebook(pass.validVectors, pass.validIndices);
    }
    const auto valid = (~paddingMask(latentLengths.to(latents.device()), latents.size(2))).unsqueeze(1).to(latents.dtype());
    out.quantized = (latents + (pass.reconstruction - latents).detach()) * valid;
    out.tokens = std::move(pass.tokens);
    out.commitLoss = pass.commit;
    out.residualNorms = std::move(pass.residualNorms);
    return out;
}

std::vector<torch::Tensor> MultiScaleQuantizerImpl::encode(const torch::Tensor& latents, const torch::Tensor& latentLengths) {
    return quantize(latents, latentLengths, /*training=*/false).tokens;
}

torch::Tensor MultiScaleQuantizerImpl::dequantize(const std::vector<torch::Tensor>& tokens) {
    if (tokens.empty() || tokens.size() > options_.scales.size())
        throw errorAt(kQuantizerWhere, 0, "dequantize needs 1.." + std::to_string(options_.scales.size()) +
                                     " scales of tokens, got " + std::to_string(tokens.size()));
    const int64_t b = tokens[0].size(0);
    const int64_t steps = tokens[0].size(1) * options_.scales[0];
    torch::NoGradGuard noGrad;
    auto sum = torch::zeros({b, options_.codeDim, steps}, codebook_.options());
    for (size_t i = 0; i < tokens.size(); ++i) {
        const int s = options_.scales[i];
        const auto& t = tokens[i];
        if (t.dim() != 2 || t.size(0) != b || t.size(1) * s != steps)
            throw errorAt(kQuantizerWhere, 0, "tokens of scale " + std::to_string(i) + " must be [" + std::to_string(b) + ", " +
                                         std::to_string(steps / s) + "], got " + shapeString(t.sizes()));
        const auto ids = t.to(codebook_.device(), torch::kLong);
        if (ids.numel() > 0 && (ids.min().item<int64_t>() < -1 || ids.max().item<int64_t>() >= options_.codebookSize))
            throw errorAt(kQuantizerWhere, 0, "tokens of scale " + std::to_string(i) + " must be in [-1, " +
                                         std::to_string(options_.codebookSize) + ")");
        const auto present = (ids >= 0).unsqueeze(2).to(codebook_.dtype());   // [B, slots, 1]
        const auto codes = codebook_.index_select(0, ids.clamp_min(0).reshape({-1})).reshape({b, t.size(1), -1}) * present;
        sum = sum + upsample(codes.permute({0, 2, 1}), s, steps);
    }
    return sum;
}

}  // namespace momask::model
