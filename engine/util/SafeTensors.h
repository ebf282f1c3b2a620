#pragma once
// The safetensors format (https://huggingface.co/docs/safetensors), torch-free:
// 8-byte little-endian header length N, N bytes of JSON {name: {dtype, shape, data_offsets}},
// optional "__metadata__" (string -> string), then the raw little-endian tensor bytes.
// Readable from Python's `safetensors` package; our writer sorts names and pads the header to 8 bytes.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace momask {

enum class DType { F32, F16, BF16, F64, I64, I32, U8, BOOL };

struct RawTensor {
    DType dtype = DType::F32;
    std::vector<int64_t> shape;
    std::vector<uint8_t> bytes;        // little-endian element data, product(shape) * size(dtype)
    // Convenience for float32 data; throws momask::Error if the dtype is not F32/F16/BF16/F64.
    std::vector<float> toFloats() const;
    static RawTensor fromFloats(const std::vector<float>& values, std::vector<int64_t> shape);
};

struct SafeTensorsFile {
    std::map<std::string, RawTensor> tensors;
    std::map<std::string, std::string> metadata;
};

// Errors (truncated file, bad JSON, offsets out of range, unknown dtype) name the file and the field.
SafeTensorsFile readSafeTensors(const std::filesystem::path& path);
// Atomic (temp file + rename).
void writeSafeTensors(const SafeTensorsFile& file, const std::filesystem::path& path);

}  // namespace momask
