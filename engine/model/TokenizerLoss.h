#pragma once
// The tokenizer's training loss (spec §2.5): SmoothL1 (beta 1) means over the valid frames
// (t < m) of normalised features,
//   total = SL1(all dims) + rootWeight * SL1(dims [0, rootDim)) + essentialWeight * SL1(dims [0, essentialDim))
//           + commitWeight * commit.
#include <torch/torch.h>

#include "engine/model/TokenizerConfig.h"

namespace momask::model {

struct TokenizerLossTerms {
    torch::Tensor total;       // scalar, the weighted sum to back-propagate
    torch::Tensor all;         // scalar, SL1 over every feature dim
    torch::Tensor root;        // scalar, SL1 over the root dims
    torch::Tensor essential;   // scalar, SL1 over the essential dims
    torch::Tensor commit;      // scalar, the commitment loss as given
};

class TokenizerLoss {
public:
    explicit TokenizerLoss(const TokenizerConfig& config);
    // reconstruction and target [B, T, D], frameLengths [B] int64, commit scalar.
    TokenizerLossTerms operator()(const torch::Tensor& reconstruction, const torch::Tensor& target,
                                  const torch::Tensor& frameLengths, const torch::Tensor& commit) const;

private:
    int rootDim_, essentialDim_;
    double rootWeight_, essentialWeight_, commitWeight_;
};

}  // namespace momask::model
