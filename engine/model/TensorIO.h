#pragma once
// torch::Tensor <-> RawTensor (engine/util/SafeTensors.h) and module weights as safetensors.
// A module's file holds one tensor per named parameter and named buffer (names as torch gives
// them, e.g. "block.0.layer.0.SelfAttention.q.weight"), in the tensor's own dtype.
#include <filesystem>
#include <map>
#include <string>

#include <torch/torch.h>

#include "engine/util/SafeTensors.h"

namespace momask::model {

// A CPU, contiguous copy with the same dtype and shape. Every DType maps (BOOL -> kBool).
torch::Tensor toTorch(const RawTensor& raw);
// A copy of `tensor` (moved to the CPU, made contiguous). Throws momask::Error for a dtype that
// safetensors (our DType) has no name for, e.g. complex.
RawTensor toRaw(const torch::Tensor& tensor);

// Every named parameter and buffer of `module`, as RawTensors.
SafeTensorsFile moduleTensors(const torch::nn::Module& module);
// Writes moduleTensors(module) plus `metadata` to `path` (atomically).
void saveModule(const torch::nn::Module& module, const std::filesystem::path& path,
                const std::map<std::string, std::string>& metadata = {});

struct ModuleLoadOptions {
    std::string prefix;                // file name = prefix + module name (e.g. "encoder.")
    bool allowUnusedTensors = false;   // else a tensor in the file that the module lacks is an error
};

// Copies the tensors of `file` into the module's parameters and buffers (converting the dtype to
// the parameter's, keeping its device). Every parameter and buffer must be present with the same
// shape; errors are momask::Error messages "SOURCE: missing tensor 'NAME'",
// "SOURCE: tensor 'NAME' has shape [..], expected [..]" and "SOURCE: unexpected tensor 'NAME'".
void loadModule(torch::nn::Module& module, const SafeTensorsFile& file, const std::string& source,
                const ModuleLoadOptions& options = {});
// readSafeTensors(path) then the above, with the path as SOURCE.
void loadModule(torch::nn::Module& module, const std::filesystem::path& path,
                const ModuleLoadOptions& options = {});

// "[2, 3]" — for error messages.
std::string shapeString(c10::IntArrayRef shape);

}  // namespace momask::model
