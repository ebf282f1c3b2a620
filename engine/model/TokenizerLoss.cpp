#include "engine/model/TokenizerLoss.h"

#include <string>

#include "engine/model/ConvBlocks.h"
#include "engine/model/TensorIO.h"
#include "engine/util/Error.h"

namespace momask::model {

namespace F = torch::nn::functional;

TokenizerLoss::TokenizerLoss(const TokenizerConfig& config)
    : rootDim_(config.rootDim),
      essentialDim_(config.essentialDim),
      rootWeight_(config.rootWeight),
      essentialWeight_(config.essentialWeight),
      commitWeight_(config.commitWeight) {}

TokenizerLossTerms TokenizerLoss::operator()(const torch::Tensor& reconstruction, const torch::Tensor& target,
                                             const torch::Tensor& frameLengths, const torch::Tensor& commit) const {
    if (reconstruction.sizes() != target.sizes() || target.dim() != 3 || target.size(2) < essentialDim_)
        throw errorAt("TokenizerLoss", 0, "reconstruction " + shapeString(reconstruction.sizes()) + " and target " +
                                              shapeString(target.sizes()) + " must be the same [B, T, D]");
    const auto valid = (~paddingMask(frameLengths.to(target.device()), target.size(1))).unsqueeze(2).to(target.dtype());
    const auto validFrames = valid.sum().clamp_min(1.0);
    const auto elementwise = F::smooth_l1_loss(reconstruction, target, F::SmoothL1LossFuncOptions().reduction(torch::kNone)) * valid;
    const auto meanOver = [&](int64_t dims) { return elementwise.slice(2, 0, dims).sum() / (validFrames * dims); };
    TokenizerLossTerms terms;
    terms.all = meanOver(target.size(2));
    terms.root = meanOver(rootDim_);
    terms.essential = meanOver(essentialDim_);
    terms.commit = commit;
    terms.total = terms.all + rootWeight_ * terms.root + essentialWeight_ * terms.essential + commitWeight_ * commit;
    return terms;
}

}  // namespace momask::model
