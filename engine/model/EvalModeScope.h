#pragma once
// Puts a module in eval mode for the lifetime of this object, then restores its training flag.
#include <torch/torch.h>

namespace momask::model {

class EvalModeScope {
public:
    explicit EvalModeScope(torch::nn::Module& module) : module_(module), wasTraining_(module.is_training()) {
        module_.eval();
    }
    ~EvalModeScope() { module_.train(wasTraining_); }
    EvalModeScope(const EvalModeScope&) = delete;
    EvalModeScope& operator=(const EvalModeScope&) = delete;

private:
    torch::nn::Module& module_;
    bool wasTraining_;
};

}  // namespace momask::model
