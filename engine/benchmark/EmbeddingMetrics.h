#pragma once
// The text-to-motion metrics of spec §5.3, on evaluator embeddings (one row per sample).
//   retrieval (mean latents):  R-precision top-1/2/3 inside pools of `pool` consecutive samples;
//                              matching score ("CLIP score"): mean cosine of the matched pairs;
//                              MM-distance: mean Euclidean distance of the matched pairs
//   distribution (h0):         FID between Gaussians fitted to two sets; diversity; multimodality
// Shapes: N samples, d embedding width. All inputs float32 on the CPU.
#include <array>
#include <cstdint>

#include <torch/torch.h>

namespace momask::benchmark {

// Rows [N, d] scaled to unit L2 norm.
torch::Tensor unitRows(const torch::Tensor& x);

struct RetrievalScores {
    std::array<double, 3> topK{};   // fraction of texts whose own motion ranks within the first k
    double matchingScore = 0.0;     // mean cosine similarity of (text i, motion i)
    double mmDistance = 0.0;        // mean L2 distance of (text i, motion i)
    int samples = 0;                // rows used: whole pools only
};

// text, motion [N, d], row i of one describing row i of the other; pool >= 2. Rows past the last
// whole pool are left out (spec: drop_last). Throws momask::Error when N < pool.
RetrievalScores retrievalScores(const torch::Tensor& text, const torch::Tensor& motion, int pool);

// Fréchet distance between N(mean_a, cov_a) and N(mean_b, cov_b) fitted to the rows of a [N, d]
// and b [M, d] (unbiased covariances): |mu_a - mu_b|^2 + tr(C_a + C_b - 2 (C_a C_b)^(1/2)), in
// float64, the matrix square root's trace from the eigenvalues of C_a^(1/2) C_b C_a^(1/2);
// clamped at 0 against round-off.
// Throws momask::Error when a set has fewer than 2 rows or the widths differ.
double frechetDistance(const torch::Tensor& a, const torch::Tensor& b);

// Mean L2 distance between the rows of `pairs` random index pairs (first indices and second
// indices each drawn without replacement, as the reference does); pairs <= N.
double diversity(const torch::Tensor& embeddings, int pairs, uint64_t seed);

// groups [P, G, d]: G generations for each of P texts. Mean over texts and `pairs` random pairs
// of generations (drawn as for diversity) of their L2 distance; pairs <= G.
double multimodality(const torch::Tensor& groups, int pairs, uint64_t seed);

}  // namespace momask::benchmark
