#include "engine/benchmark/EmbeddingMetrics.h"

#include <algorithm>
#include <string>

#include "engine/util/Error.h"

namespace momask::benchmark {

namespace {

// Two index sequences of length `pairs`, each a prefix of a permutation of [0, n).
std::pair<torch::Tensor, torch::Tensor> randomPairs(int64_t n, int pairs, uint64_t seed) {
    if (pairs < 1 || pairs > n)
        throw Error("diversity: " + std::to_string(pairs) + " pairs need between 1 and " + std::to_string(n) + " samples");
    torch::Generator generator = at::detail::createCPUGenerator(seed);
    return {torch::randperm(n, generator).narrow(0, 0, pairs), torch::randperm(n, generator).narrow(0, 0, pairs)};
}

}  // namespace

torch::Tensor unitRows(const torch::Tensor& x) {
    return torch::nn::functional::normalize(x, torch::nn::functional::NormalizeFuncOptions().dim(1));
}

RetrievalScores retrievalScores(const torch::Tensor& text, const torch::Tensor& motion, int pool) {
    if (text.sizes() != motion.sizes() || text.dim() != 2)
        throw Error("retrieval scores: text and motion embeddings must both be [N, d]");
    if (pool < 2 || text.size(0) < pool)
        throw Error("retrieval scores: " + std::to_string(text.size(0)) + " samples for a pool of " + std::to_string(pool));
    RetrievalScores scores;
    const int64_t pools = text.size(0) / pool;
    scores.samples = static_cast<int>(pools * pool);
    const torch::Tensor t = unitRows(text.narrow(0, 0, scores.samples).to(torch::kFloat64));
    const torch::Tensor m = unitRows(motion.narrow(0, 0, scores.samples).to(torch::kFloat64));
    for (int64_t p = 0; p < pools; ++p) {
        const torch::Tensor similarity = torch::mm(t.narrow(0, p * pool, pool), m.narrow(0, p * pool, pool).t());
        // Rank of the matched motion = motions scoring strictly higher than it.
        const torch::Tensor rank = (similarity > similarity.diagonal().unsqueeze(1)).sum(1);
        for (int k = 0; k < 3; ++k) scores.topK[k] += (rank < k + 1).sum().item<double>();
    }
    for (double& hits : scores.topK) hits /= scores.samples;
    scores.matchingScore = (t * m).sum(1).mean().item<double>();
    scores.mmDistance = (text.narrow(0, 0, scores.samples) - motion.narrow(0, 0, scores.samples))
                            .to(torch::kFloat64).norm(2, 1).mean().item<double>();
    return scores;
}

double frechetDistance(const torch::Tensor& a, const torch::Tensor& b) {
    if (a.dim() != 2 || b.dim() != 2 || a.size(1) != b.size(1))
        throw Error("FID: both sets must be [N, d] with the same d");
    if (a.size(0) < 2 || b.size(0) < 2) throw Error("FID: each set needs at least 2 samples");
    const auto gaussian = [](const torch::Tensor& x) {
        const torch::Tensor rows = x.to(torch::kFloat64);
        const torch::Tensor mean = rows.mean(0);
        const torch::Tensor centred = rows - mean;
        return std::make_pair(mean, torch::mm(centred.t(), centred) / static_cast<double>(rows.size(0) - 1));
    };
    const auto [meanA, covA] = gaussian(a);
    const auto [meanB, covB] = gaussian(b);
    // C_a^(1/2) from the symmetric eigen-decomposition (eigenvalues clamped at 0 against round-off).
    const auto [valuesA, vectorsA] = torch::linalg::eigh(covA, "L");
    const torch::Tensor rootA = torch::mm(vectorsA * valuesA.clamp_min(0).sqrt().unsqueeze(0), vectorsA.t());
    const torch::Tensor middle = torch::mm(torch::mm(rootA, covB), rootA);
    const torch::Tensor traceRoot = torch::linalg::eigvalsh(0.5 * (middle + middle.t()), "L").clamp_min(0).sqrt().sum();
    const double distance = ((meanA - meanB).pow(2).sum() + covA.trace() + covB.trace() - 2.0 * traceRoot).item<double>();
    return std::max(0.0, distance);   // >= 0 in exact arithmetic; round-off can dip below
}

double diversity(const torch::Tensor& embeddings, int pairs, uint64_t seed) {
    const auto [first, second] = randomPairs(embeddings.size(0), pairs, seed);
    return (embeddings.index_select(0, first) - embeddings.index_select(0, second)).to(torch::kFloat64).norm(2, 1).mean().item<double>();
}

double multimodality(const torch::Tensor& groups, int pairs, uint64_t seed) {
    if (groups.dim() != 3) throw Error("multimodality: generations must be [texts, generations, d]");
    const auto [first, second] = randomPairs(groups.size(1), pairs, seed);
    return (groups.index_select(1, first) - groups.index_select(1, second)).to(torch::kFloat64).norm(2, 2).mean().item<double>();
}

}  // namespace momask::benchmark
