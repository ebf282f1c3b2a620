#pragma once
// Multi-scale residual vector quantiser with ONE codebook shared by all scales (spec §2.4,
// "HRQuantizeEMAResetV2"). Works on latents [B, C, N] (C = code dim, N latent steps) with latent
// lengths n [B] int64 (steps t < n[b] are valid).
//
// Scale i has down-sampling factor s_i (coarse first, last 1) and N / s_i token slots, of which the
// first n / s_i (floor) are real tokens; later slots hold -1 (no token, decodes to a zero vector).
// Per scale: zero the residual at t >= n; area-down-sample it (mean of s_i consecutive steps); pick
// the nearest code per slot; linearly up-sample the codes back to N (align_corners = false); subtract
// from the residual and add to the reconstruction. N must be divisible by every s_i.
//
// The codebook [K, C] is a buffer (no gradient) updated by an exponential moving average once per
// training call over the valid residual vectors of all scales:
//   sum_k   = mu sum_k   + (1 - mu) (sum of vectors assigned to k)
//   count_k = mu count_k + (1 - mu) (number of vectors assigned to k)
//   code_k  = sum_k / count_k, except dead codes (count_k < deadCodeThreshold) which are replaced.
// Choices that differ from the reference code, on purpose:
// - Dead codes are revived at every update by a random draw (without replacement where possible)
//   from this batch's valid residual vectors of all scales. The reference replaces them with the
//   first K batch vectors and only when the batch holds more than 5K vectors, which never happens
//   at our small batches (32 clips x ~30 latent steps), so codes would stay dead for good.
// - The first training call initialises the codebook from a random draw of the first scale's valid
//   residual vectors (with replacement and N(0, (0.01/sqrt C)^2) noise when there are fewer than
//   K), not from the first K rows.
// - The EMA state (code_sum, code_count) is saved with the codebook, so training can resume
//   exactly; code_count all zero means "never trained" (the next training call initialises).
// - The commitment loss is a true mean over valid steps and channels (the reference divides by
//   N_valid * 80 instead of N_valid * C), averaged over scales.
// - encode() masks padded latents with the real latent lengths (the reference passes frame lengths,
//   so its padding is not masked).
// While training the code choice is stochastic, argmax(-dist / tau + Gumbel); otherwise argmin.
#include <cstdint>
#include <vector>

#include <torch/torch.h>

namespace momask::model {

struct QuantizerOptions {
    std::vector<int> scales = {4, 2, 1};
    int codebookSize = 512;
    int codeDim = 128;
    double emaDecay = 0.99;
    double deadCodeThreshold = 1.0;
    double gumbelTemperature = 0.5;
};

struct QuantizerOutput {
    torch::Tensor quantized;               // [B, C, N] x + sg(fhat - x) (straight-through), 0 at t >= n
    std::vector<torch::Tensor> tokens;     // per scale [B, N / s] int64, -1 past the valid tokens
    torch::Tensor commitLoss;              // scalar, mean over scales of mean((x - sg(fhat))^2) on valid steps
    torch::Tensor perplexity;              // scalar, exp(entropy of this batch's code usage, all scales)
    std::vector<double> residualNorms;     // per scale: mean ||residual|| over valid steps after that scale
    int64_t usedCodes = 0;                 // distinct codes chosen in this batch (all scales)
    int64_t revivedCodes = 0;              // dead codes replaced by this call's EMA update (training only)
};

class MultiScaleQuantizerImpl : public torch::nn::Module {
public:
    explicit MultiScaleQuantizerImpl(QuantizerOptions options);

    // Training mode: stochastic choice, codebook initialisation on the first call, EMA update and
    // dead-code revival. Eval mode: nearest code, no update.
    QuantizerOutput forward(const torch::Tensor& latents, const torch::Tensor& latentLengths);
    // Nearest-code tokens per scale ([B, N / s_i] int64, -1 past n / s_i); never updates the codebook.
    std::vector<torch::Tensor> encode(const torch::Tensor& latents, const torch::Tensor& latentLengths);
    // Sum over the given scales (a prefix of the scale list, tokens.size() <= scale count) of the
    // up-sampled codes: [B, C, N], N = tokens[i].size(1) * s_i. A -1 token adds nothing, so a scale
    // can also be left out by passing all -1.
    torch::Tensor dequantize(const std::vector<torch::Tensor>& tokens);

    const std::vector<int>& scales() const { return options_.scales; }
    const torch::Tensor& codebook() const { return codebook_; }   // [K, C]
    bool initialised() const;

private:
    struct Pass;
    Pass quantize(const torch::Tensor& latents, const torch::Tensor& latentLengths, bool training);
    torch::Tensor nearest(const torch::Tensor& vectors, bool stochastic) const;   // [M, C] -> [M]
    int64_t updateCodebook(const torch::Tensor& vectors, const torch::Tensor& indices);
    void initialiseCodebook(const torch::Tensor& vectors);
    torch::Tensor upsample(const torch::Tensor& codes, int scale, int64_t steps) const;

    QuantizerOptions options_;
    torch::Tensor codebook_, codeSum_, codeCount_;
};
TORCH_MODULE(MultiScaleQuantizer);

}  // namespace momask::model
