#include "engine/model/TensorIO.h"

#include <cstring>
#include <set>
#include <sstream>

#include "engine/util/Error.h"

namespace momask::model {
namespace {

torch::ScalarType scalarType(DType dtype) {
    switch (dtype) {
        case DType::F32: return torch::kFloat32;
        case DType::F16: return torch::kFloat16;
        case DType::BF16: return torch::kBFloat16;
        case DType::F64: return torch::kFloat64;
        case DType::I64: return torch::kInt64;
        case DType::I32: return torch::kInt32;
        case DType::U8: return torch::kUInt8;
        case DType::BOOL: return torch::kBool;
    }
    throw Error("unknown DType");
}

DType dtypeOf(torch::ScalarType type) {
    switch (type) {
        case torch::kFloat32: return DType::F32;
        case torch::kFloat16: return DType::F16;
        case torch::kBFloat16: return DType::BF16;
        case torch::kFloat64: return DType::F64;
        case torch::kInt64: return DType::I64;
        case torch::kInt32: return DType::I32;
        case torch::kUInt8: return DType::U8;
        case torch::kBool: return DType::BOOL;
        default: throw Error(std::string("tensor dtype ") + c10::toString(type) + " has no safetensors name");
    }
}

// Parameters and buffers by name (torch keeps the two name sets disjoint).
std::map<std::string, torch::Tensor> namedTensors(const torch::nn::Module& module) {
    std::map<std::string, torch::Tensor> tensors;
    for (const auto& item : module.named_parameters()) tensors.emplace(item.key(), item.value());
    for (const auto& item : module.named_buffers()) tensors.emplace(item.key(), item.value());
    return tensors;
}

}  // namespace

std::string shapeString(c10::IntArrayRef shape) {
    std::ostringstream out;
    out << "[";
    for (size_t i = 0; i < shape.size(); ++i) out << (i ? ", " : "") << shape[i];
    out << "]";
    return out.str();
}

torch::Tensor toTorch(const RawTensor& raw) {
    torch::Tensor tensor = torch::empty(raw.shape, torch::TensorOptions().dtype(scalarType(raw.dtype)));
    const size_t expected = static_cast<size_t>(tensor.nbytes());
    if (raw.bytes.size() != expected)
        throw Error("tensor of shape " + shapeString(raw.shape) + " and dtype " + dtypeName(raw.dtype) + " needs " +
                    std::to_string(expected) + " bytes, has " + std::to_string(raw.bytes.size()));
    if (expected > 0) std::memcpy(tensor.data_ptr(), raw.bytes.data(), expected);
    return tensor;
}

RawTensor toRaw(const torch::Tensor& tensor) {
    const torch::Tensor cpu = tensor.detach().to(torch::kCPU).contiguous();
    RawTensor raw;
    raw.dtype = dtypeOf(cpu.scalar_type());
    raw.shape.assign(cpu.sizes().begin(), cpu.sizes().end());
    raw.bytes.resize(static_cast<size_t>(cpu.nbytes()));
    if (!raw.bytes.empty()) std::memcpy(raw.bytes.data(), cpu.data_ptr(), raw.bytes.size());
    return raw;
}

SafeTensorsFile moduleTensors(const torch::nn::Module& module) {
    SafeTensorsFile file;
    for (const auto& [name, tensor] : namedTensors(module)) file.tensors.emplace(name, toRaw(tensor));
    return file;
}

void saveModule(const torch::nn::Module& module, const std::filesystem::path& path,
                const std::map<std::string, std::string>& metadata) {
    SafeTensorsFile file = moduleTensors(module);
    file.metadata = metadata;
    writeSafeTensors(file, path);
}

void loadModule(torch::nn::Module& module, const SafeTensorsFile& file, const std::string& source,
                const ModuleLoadOptions& options) {
    const std::map<std::string, torch::Tensor> targets = namedTensors(module);
    std::set<std::string> used;
    torch::NoGradGuard noGrad;
    for (const auto& [name, target] : targets) {
        const std::string fileName = options.prefix + name;
        const auto found = file.tensors.find(fileName);
        if (found == file.tensors.end()) throw errorAt(source, 0, "missing tensor '" + fileName + "'");
        const RawTensor& raw = found->second;
        if (!c10::IntArrayRef(raw.shape).equals(target.sizes()))
            throw errorAt(source, 0, "tensor '" + fileName + "' has shape " + shapeString(raw.shape) + ", expected " +
                                         shapeString(target.sizes()));
        try {
            target.copy_(toTorch(raw).to(target.scalar_type()));
        } catch (const Error& e) {
            throw errorAt(source, 0, "tensor '" + fileName + "': " + e.what());
        }
        used.insert(fileName);
    }
    if (options.allowUnusedTensors) return;
    for (const auto& [name, raw] : file.tensors)
        if (!used.count(name)) throw errorAt(source, 0, "unexpected tensor '" + name + "'");
}

void loadModule(torch::nn::Module& module, const std::filesystem::path& path, const ModuleLoadOptions& options) {
    loadModule(module, readSafeTensors(path), path.string(), options);
}

}  // namespace momask::model
